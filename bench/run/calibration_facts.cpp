#include "run/calibration_facts.hpp"

#include <algorithm>

#include <fmt/core.h>
#include <fmt/ranges.h>

namespace litbench {
namespace {

nlohmann::json work_json(const CaseWork& work) {
    nlohmann::json steps = nlohmann::json::array();
    for (const WorkStep& s : work.steps) steps.push_back({{"draws", s.draws}, {"timed_ns_per_frame", s.timed_ns_per_frame}});
    return {{"draws_per_frame", work.draws_per_frame}, {"submission_bound", work.submission_bound}, {"steps", steps},
            {"pixel_scaling", work.pixel_scaling}};
}

nlohmann::json optional_json(const std::optional<double>& value) { return value ? nlohmann::json(*value) : nlohmann::json(nullptr); }

nlohmann::json reading_json(const GpuReading& r) {
    return {{"clock_mhz", optional_json(r.clock_mhz)},
            {"default_clock_mhz", optional_json(r.default_clock_mhz)},
            {"pstate", r.pstate ? nlohmann::json(*r.pstate) : nlohmann::json(nullptr)},
            {"temperature_c", optional_json(r.temperature_c)},
            {"power_w", optional_json(r.power_w)},
            {"energy_j", optional_json(r.energy_j)}};
}

nlohmann::json visits_json(const std::vector<VisitClocks>& visits) {
    nlohmann::json out = nlohmann::json::array();
    for (const VisitClocks& v : visits)
        out.push_back({{"group", v.group}, {"visit", v.visit}, {"before", reading_json(v.before)}, {"after", reading_json(v.after)},
                       {"frames", v.frames}, {"throttled", v.throttled}, {"energy_per_frame_j", optional_json(v.energy_per_frame_j)}});
    return out;
}

}  // namespace

VisitClocks visit_clocks(std::string group, int visit, const GpuReading& before, const GpuReading& after, double frames) {
    VisitClocks v{.group = std::move(group), .visit = visit, .before = before, .after = after, .frames = frames};
    v.throttled = throttled(before) || throttled(after);
    if (before.energy_j && after.energy_j && frames > 0 && *after.energy_j >= *before.energy_j)
        v.energy_per_frame_j = (*after.energy_j - *before.energy_j) / frames;
    return v;
}

nlohmann::json to_json(const CalibrationFacts& facts) {
    nlohmann::json out = {{"device", nullptr}, {"anchor", work_json(facts.anchor)}, {"groups", nlohmann::json::object()},
                          {"sensor", facts.sensor}, {"visits", visits_json(facts.visits)},
                          {"timing_target", to_string(facts.timing_target)}, {"scored_target", to_string(ColourFormat::rgba32f)}};
    if (facts.device)
        out["device"] = {{"iterations", facts.device->iterations},
                         {"frame_ns", facts.device->frame_ns},
                         {"ramp_s", facts.device->ramp_s},
                         {"trials", facts.device->decision.trials.size()},
                         {"mode", to_string(facts.device->decision.mode)},
                         {"agreement", facts.device->decision.agreement}};
    for (const auto& [id, plan] : facts.groups) {
        nlohmann::json members = nlohmann::json::array();
        for (const CaseWork& w : plan.members) members.push_back(work_json(w));
        out["groups"][id] = {{"clock", to_string(plan.clock.mode)}, {"clock_reason", plan.clock.reason},
                             {"draws_per_frame", plan.draws_per_frame}, {"submission_bound", plan.submission_bound},
                             {"shading_bound", plan.shading_bound},
                             {"members", members}};
    }
    // What the analysis warns of (results/run_analysis.hpp), written once here.
    out["warnings"] = calibration_warnings(facts);
    return out;
}

std::vector<std::string> groups_where(const CalibrationFacts& facts, bool (*what)(const GroupPlan&)) {
    std::vector<std::string> ids;
    for (const auto& [id, plan] : facts.groups)
        if (what(plan)) ids.push_back(id);
    return ids;
}

std::vector<std::string> throttled_groups(const CalibrationFacts& facts) {
    std::vector<std::string> ids;
    for (const VisitClocks& v : facts.visits)
        if (v.throttled && std::ranges::find(ids, v.group) == ids.end()) ids.push_back(v.group);
    return ids;
}

}  // namespace litbench

namespace litbench {

std::vector<std::string> calibration_warnings(const CalibrationFacts& facts) {
    std::vector<std::string> lines;
    const auto add = [&](const std::vector<std::string>& ids, const char* what) {
        if (!ids.empty()) lines.push_back(fmt::format("{} groups {}: {}", ids.size(), what, fmt::join(ids, ", ")));
    };
    add(groups_where(facts, [](const GroupPlan& g) { return g.submission_bound; }),
        "submission-bound (fixed costs dominate; variants look alike by construction)");
    add(groups_where(facts, [](const GroupPlan& g) { return !g.shading_bound; }),
        "whose time does not scale with the pixels shaded (fixed costs set it; shading differences are understated)");
    add(throttled_groups(facts), "with a visit below 75% of the GPU's default clock (throttled: nvbench's rule)");
    return lines;
}

}  // namespace litbench
