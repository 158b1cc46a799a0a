#include "history/case_series.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "history/change_points.hpp"
#include "history/run_spread.hpp"

namespace litbench {

const char* to_string(SeriesKind kind) { return kind == SeriesKind::ratio ? "ratio" : "anchor-normalised time"; }
const char* to_string(StepCause cause) {
    switch (cause) {
        case StepCause::own_source: return "its source changed";
        case StepCause::baseline_source: return "its baseline's source changed";
        case StepCause::anchor_source: return "the anchor's source changed";
        case StepCause::none: return "no source change";
    }
    return "?";
}

const char* to_string(MachineEventKind kind) { return kind == MachineEventKind::step ? "step" : "run"; }

std::vector<CaseSeries> case_series(const std::vector<CasePoint>& points) {
    std::vector<CaseSeries> out;
    for (const CasePoint& p : points) {
        if (out.empty() || out.back().device_key != p.device_key || out.back().settings_key != p.settings_key ||
            out.back().case_id != p.case_id)
            out.push_back({p.device_key, p.settings_key, p.case_id, p.family, {}});
        out.back().points.push_back(p);
    }
    return out;
}

namespace {

// Per point, the log of its run's anchor time over the series' median: how
// far the machine's state was from usual when the case was measured.
std::vector<double> machine_deviations(const std::vector<CasePoint>& points) {
    std::vector<double> anchors;
    for (const CasePoint& p : points) anchors.push_back(p.run_anchor_ns);
    const RunSpread spread = run_spread(anchors);
    std::vector<double> out;
    for (const CasePoint& p : points) out.push_back(p.run_anchor_ns > 0 && spread.median > 0 ? std::log(p.run_anchor_ns / spread.median) : 0.0);
    return out;
}

StepCause cause_at(const std::vector<CasePoint>& points, std::size_t i) {
    if (i > 0 && points[i].source_hash != points[i - 1].source_hash) return StepCause::own_source;
    if (i > 0 && points[i].baseline_hash != points[i - 1].baseline_hash) return StepCause::baseline_source;
    if (i > 0 && points[i].anchor_hash != points[i - 1].anchor_hash) return StepCause::anchor_source;
    return StepCause::none;
}

// Whether the machine itself moved where a case's step starts: the anchor's
// median after `i` against before, beyond the machine threshold of the
// spread on either side. A run judged against a busy start (the first runs
// of a history) is no machine event by the machine state's rule, but the
// anchor's own level says what changed.
bool anchor_moved_at(const std::vector<CasePoint>& points, std::size_t i) {
    std::vector<double> before, after;
    for (std::size_t k = 0; k < points.size(); ++k)
        if (points[k].run_anchor_ns > 0) (k < i ? before : after).push_back(points[k].run_anchor_ns);
    if (before.empty() || after.empty()) return false;
    const RunSpread b = run_spread(before), a = run_spread(after);
    return is_machine_event(std::log(a.median / b.median), std::max(a.spread, b.spread));
}

}  // namespace

std::vector<CaseChange> case_changes(const CaseSeries& series, const std::set<std::int64_t>& machine_event_runs) {
    const std::vector<double> machine = machine_deviations(series.points);
    std::vector<CaseChange> out;
    for (const SeriesKind kind : {SeriesKind::anchor_normalised, SeriesKind::ratio}) {
        std::vector<double> logs;
        for (const CasePoint& p : series.points) {
            const double v = kind == SeriesKind::ratio ? p.ratio : p.anchor_ratio;
            if (v <= 0) break;  // results without an anchor: no series
            logs.push_back(std::log(v));
        }
        if (logs.size() != series.points.size()) continue;
        for (const ChangePoint& c : find_change_points(logs, machine)) {
            const CasePoint& at = series.points[c.index];
            const StepCause cause = cause_at(series.points, c.index);
            const bool with_machine =
                cause == StepCause::none && (machine_event_runs.contains(at.run) || anchor_moved_at(series.points, c.index));
            out.push_back({kind, at.run, at.date, at.commit, c.size, c.confidence, cause, with_machine});
        }
    }
    return out;
}

std::vector<MachineEvent> machine_events(const std::vector<StoredRun>& runs) {
    std::map<std::string, std::vector<const StoredRun*>> by_anchor;
    for (const StoredRun& r : runs)
        if (r.anchor_ns > 0) by_anchor[r.anchor_hash].push_back(&r);
    std::vector<MachineEvent> out;
    for (const auto& [hash, series] : by_anchor) {
        // Each run as it judged itself when it ended: against the usual state before it.
        std::vector<double> anchors, logs;
        for (const StoredRun* r : series) anchors.push_back(r->anchor_ns), logs.push_back(std::log(r->anchor_ns));
        const MachineHistory history = machine_history(anchors);
        for (std::size_t i = 0; i < series.size(); ++i)
            if (history.states[i].differs)
                out.push_back({series[i]->id, series[i]->date, series[i]->commit, MachineEventKind::run, history.states[i].deviation, 1.0});
        for (const ChangePoint& c : find_change_points(logs, {}))
            out.push_back({series[c.index]->id, series[c.index]->date, series[c.index]->commit, MachineEventKind::step, c.size, c.confidence});
    }
    std::ranges::sort(out, {}, &MachineEvent::run);
    return out;
}

std::set<std::int64_t> event_runs(const std::vector<MachineEvent>& events) {
    std::set<std::int64_t> out;
    for (const MachineEvent& e : events) out.insert(e.run);
    return out;
}

nlohmann::json to_json(const CaseChange& c) {
    return {{"series", to_string(c.kind)}, {"run", c.run}, {"date", c.date}, {"commit", c.commit},
            {"size", c.size}, {"confidence", c.confidence}, {"cause", to_string(c.cause)}, {"machine_event", c.machine_event}};
}

nlohmann::json to_json(const MachineEvent& e) {
    return {{"run", e.run}, {"date", e.date}, {"commit", e.commit}, {"kind", to_string(e.kind)}, {"deviation", e.deviation}, {"confidence", e.confidence}};
}

nlohmann::json to_json(const CasePoint& p, bool machine_event) {
    return {{"run", p.run},           {"date", p.date},           {"commit", p.commit},         {"ratio", p.ratio},
            {"ratio_low", p.ratio_low}, {"ratio_high", p.ratio_high}, {"anchor_ratio", p.anchor_ratio}, {"median_ns", p.median_ns},
            {"anchor_ns", p.run_anchor_ns}, {"source_hash", p.source_hash}, {"machine_event", machine_event}};
}

}  // namespace litbench
