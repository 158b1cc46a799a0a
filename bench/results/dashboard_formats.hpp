#pragma once
// A run in the forms dashboards and CI gates read as they are
// (docs/dashboards.md):
//   gbench-aggregates  Google Benchmark JSON with one entry per case, the
//                      "<id>_median" aggregate (results.json's, litbench's
//                      fields included), no per-sample iterations: readers
//                      that take every entry as a benchmark (github-action-
//                      benchmark's googlecpp) see each case once.
//   bencher            Bencher Metric Format: {case id: {"latency": {value,
//                      lower_value, upper_value}}}, the median and its 95% CI
//                      in ns, Bencher's built-in latency measure.
#include <string>

#include <nlohmann/json.hpp>

#include "core/name_table.hpp"
#include "results/run_results.hpp"

namespace litbench {

enum class DashboardFormat { gbench_aggregates, bencher };
inline constexpr NamedValue<DashboardFormat> dashboard_format_names[] = {
    {DashboardFormat::gbench_aggregates, "gbench-aggregates"}, {DashboardFormat::bencher, "bencher"}};

// InputError listing the formats for any other name.
DashboardFormat parse_dashboard_format(const std::string& name);

nlohmann::json dashboard_json(const RunResults& results, DashboardFormat format);

}  // namespace litbench
