#pragma once
// The order a reader expects of a sweep's groups wherever they are listed
// (findings, summary.md): by family, then scene, then axis values as the
// numbers they hold, so lights=1, 8, 32 and not 1, 32, 8.
#include <map>
#include <string>
#include <vector>

#include "results/run_results.hpp"

namespace litbench {

// Axis values compared as the numbers they hold ("8" < "32", "32x24" < "128x96"), else as text.
bool axis_value_less(const std::string& a, const std::string& b);

// A group's place: its scene, then its axis values, compared axis by axis.
bool place_less(const std::string& scene_a, const std::map<std::string, std::string>& axes_a, const std::string& scene_b,
                const std::map<std::string, std::string>& axes_b);

// The cases of each group, in their stored order, the groups in sweep order.
std::vector<std::vector<const CaseResult*>> groups_in_sweep_order(const std::vector<CaseResult>& cases);

}  // namespace litbench
