#include "results/dashboard_formats.hpp"

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

using nlohmann::json;

json gbench_aggregates(const RunResults& results) {
    json j = to_json(results);
    json& entries = j["benchmarks"];
    json aggregates = json::array();
    for (json& e : entries)
        if (e.value("run_type", "") == "aggregate") aggregates.push_back(std::move(e));
    entries = std::move(aggregates);
    return j;
}

json bencher(const RunResults& results) {
    json j = json::object();
    for (const CaseResult& c : results.cases)
        j[c.id] = {{"latency", {{"value", c.median_ns}, {"lower_value", c.ci_low_ns}, {"upper_value", c.ci_high_ns}}}};
    return j;
}

}  // namespace

DashboardFormat parse_dashboard_format(const std::string& name) {
    if (const auto format = value_named(dashboard_format_names, name)) return *format;
    throw InputError(fmt::format("--format '{}': expected {}", name, names_of(dashboard_format_names, " or ")));
}

json dashboard_json(const RunResults& results, DashboardFormat format) {
    return format == DashboardFormat::bencher ? bencher(results) : gbench_aggregates(results);
}

}  // namespace litbench
