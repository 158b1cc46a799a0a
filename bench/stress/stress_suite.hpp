#pragma once
// `litbench stress`: every variant that runs on a stress case's base scene,
// drawn on the case and on the case with its first light moved by one ULP,
// scored against the float64 reference.
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "gl/context.hpp"
#include "spec/catalogue.hpp"
#include "spec/stress_case.hpp"
#include "stress/stress_score.hpp"

namespace litbench {

struct StressOptions {
    std::string filter;       // regex on variant ids; empty: all
    std::string family;       // only this family's variants; empty: all
    std::string case_filter;  // regex on case names; empty: all
    std::optional<std::filesystem::path> images_dir;  // --images: images and heatmaps of what is not robust
};

struct StressReport {
    std::vector<StressCase> cases;  // those that ran
    std::vector<StressScore> scores;
};

using StressProgress = std::function<void(const std::string& line)>;
// Called after each case with everything so far, so an interrupted run keeps it.
using StressCheckpoint = std::function<void(const StressReport& so_far)>;

StressReport run_stress(GlContext& context, const Catalogue& catalogue, const DataPaths& paths,
                        const std::vector<StressCase>& cases, const StressOptions& options,
                        const StressProgress& progress = {}, const StressCheckpoint& checkpoint = {});

// Which variants each case will drive (those that run on its base scene and
// can shade it, plus any it names in `catches` or `holds`), before any GL
// work: empty when the filters match nothing. InputError for a malformed filter.
struct StressPlanEntry {
    const StressCase* stress_case;
    std::vector<const VariantSpec*> variants;
};
std::vector<StressPlanEntry> stress_plan(const Catalogue& catalogue, const std::vector<StressCase>& cases,
                                         const StressOptions& options);

// What the data claims and this run contradicts: a variant with [stress]
// robust = true that was not robust, a case's `catches` found robust, a
// case's `holds` found not robust. Pairs the run filtered out are not judged.
std::vector<std::string> expectation_failures(const StressReport& report, const Catalogue& catalogue);

// Moves the first light by one ULP in every coordinate of both its eye-space
// and its world-space position: the smallest change of input each formulation
// can see (a ULP of the scene file's local coordinates vanishes far from the origin).
void move_first_light_one_ulp(Scene& scene);

}  // namespace litbench
