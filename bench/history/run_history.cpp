#include "history/run_history.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "history/case_series.hpp"
#include "history/run_spread.hpp"
#include "measure/student_t.hpp"

namespace litbench {
namespace {

// The device's earlier anchor times of this anchor workload, oldest first.
std::vector<double> earlier_anchors(const std::vector<StoredRun>& runs, const std::string& hash) {
    std::vector<double> out;
    for (const StoredRun& r : runs)
        if (r.anchor_ns > 0 && r.anchor_hash == hash) out.push_back(r.anchor_ns);
    return out;
}

// This case's earlier ratios where it and its baseline ran the same code.
std::vector<double> earlier_ratios(const CaseSeries& series, const CaseResult& c, const std::string& baseline_hash) {
    std::vector<double> out;
    for (const CasePoint& p : series.points)
        if (p.source_hash == c.source_hash && p.baseline_hash == baseline_hash) out.push_back(p.ratio);
    return out;
}

std::map<std::string, CaseSeries> series_by_case(const HistoryStore& store, const RunContext& context) {
    std::map<std::string, CaseSeries> out;
    for (CaseSeries& s : case_series(store.points({.device_key = device_key(context), .settings_key = settings_key(context)})))
        out.emplace(s.case_id, std::move(s));
    return out;
}

std::string baseline_hash_of(const RunResults& r, const CaseResult& c) {
    const auto baseline = std::ranges::find(r.cases, c.baseline, &CaseResult::id);
    return baseline == r.cases.end() ? "" : baseline->source_hash;
}

}  // namespace

void judge_against_history(const HistoryStore& store, RunResults& results) {
    const std::vector<StoredRun> runs = store.runs(device_key(results.context));
    MachineState state = machine_state(anchor_median_ns(results.context), machine_history(earlier_anchors(runs, anchor_hash(results.context))).usual);
    const std::map<std::string, CaseSeries> series = series_by_case(store, results.context);
    std::vector<CaseResult*> outside;
    std::size_t judged = 0;
    for (CaseResult& c : results.cases) {
        const auto s = series.find(c.id);
        if (c.id == c.baseline || c.reused || s == series.end()) continue;
        const std::optional<AcrossRuns> across = across_runs(earlier_ratios(s->second, c, baseline_hash_of(results, c)));
        if (!across) continue;
        c.across = *across;
        ++judged;
        if (c.ratio < across->low || c.ratio > across->high) outside.push_back(&c);
    }
    judge_ratios(state, judged, outside.size());
    for (CaseResult* c : outside) c->across.in_machine_state = state.differs;
    results.context.history = {{"file", store.file().string()}, {"earlier_runs", runs.size()}, {"machine_state", to_json(state)}};
}

namespace {

// How many runs the report's trends show: the window the intervals use, and more.
constexpr std::size_t trend_runs = 30;

nlohmann::json case_trend(CaseSeries series, const CaseResult& c, const std::set<std::int64_t>& event_runs) {
    if (series.points.size() > trend_runs) series.points.erase(series.points.begin(), series.points.end() - trend_runs);
    nlohmann::json points = nlohmann::json::array(), changes = nlohmann::json::array();
    for (const CasePoint& p : series.points) points.push_back(to_json(p, event_runs.contains(p.run)));
    for (const CaseChange& change : case_changes(series, event_runs)) changes.push_back(to_json(change));
    nlohmann::json out = {{"id", c.id}, {"variant", c.variant}, {"baseline", c.id == c.baseline}, {"points", points}, {"changes", changes}};
    if (c.across.runs > 0)
        out["across_runs"] = {{"runs", c.across.runs}, {"ratio", c.across.ratio}, {"low", c.across.low}, {"high", c.across.high}};
    return out;
}

}  // namespace

nlohmann::json history_trends(const HistoryStore& store, const RunResults& results) {
    nlohmann::json events = nlohmann::json::array();
    const std::vector<MachineEvent> machine = machine_events(store.runs(device_key(results.context)));
    for (const MachineEvent& e : machine) events.push_back(to_json(e));
    const std::set<std::int64_t> machine_runs = event_runs(machine);
    const std::map<std::string, CaseSeries> series = series_by_case(store, results.context);
    std::map<std::string, nlohmann::json> families;
    for (const CaseResult& c : results.cases) {
        const auto s = series.find(c.id);
        if (s == series.end() || c.aa_copy) continue;
        families[c.family].push_back(case_trend(s->second, c, machine_runs));  // a copy: the trend keeps the last runs
    }
    nlohmann::json out = {{"machine_events", events}, {"families", nlohmann::json::array()}};
    for (auto& [family, cases] : families) out["families"].push_back({{"family", family}, {"cases", std::move(cases)}});
    return out;
}

// Two runs of one build differ by sqrt(2) spreads (a standard deviation);
// with the spread estimated from n runs, t(n - 1) of those bound 95% of the
// differences: 4.5 spreads from 4 runs, 3.0 from 20 (2.8 with a known spread).
double between_run_floor(const RunSpread& s) {
    return std::expm1(student_t_quantile(0.95, static_cast<double>(s.runs - 1)) * std::sqrt(2.0) * s.spread);
}

// The spreads of the machine's usual state: runs that were machine events
// (each judged against the runs before it) are left out, or a busy stretch of
// the history would widen every floor until nothing is ever called.
HistorySpreads history_spreads(const HistoryStore& store, const RunResults& before, const RunResults& after) {
    HistorySpreads out;
    std::vector<StoredRun> runs = store.runs(device_key(after.context));
    const std::set<std::int64_t> events = event_runs(machine_events(runs));
    std::erase_if(runs, [&](const StoredRun& r) { return events.contains(r.id); });
    const RunSpread machine = run_spread(earlier_anchors(runs, anchor_hash(after.context)));
    if (machine.runs >= min_history_runs) out.machine_threshold = machine_event_threshold(machine.spread), out.machine_runs = machine.runs;
    const std::map<std::string, CaseSeries> series = series_by_case(store, after.context);
    for (const CaseResult& c : before.cases) {
        const auto s = series.find(c.id);
        if (s == series.end()) continue;
        std::vector<double> anchor, time;  // anchor ratios only where the anchor was the after run's
        for (const CasePoint& p : s->second.points) {
            if (p.source_hash != c.source_hash || events.contains(p.run)) continue;
            time.push_back(p.median_ns);
            if (p.anchor_hash == anchor_hash(after.context)) anchor.push_back(p.anchor_ratio);
        }
        const auto last = [](const std::vector<double>& v) { return std::span(v).subspan(v.size() > history_window ? v.size() - history_window : 0); };
        const RunSpread a = run_spread(last(anchor)), t = run_spread(last(time));
        if (a.runs >= min_history_runs) out.anchor_floor[c.id] = between_run_floor(a);
        if (t.runs >= min_history_runs) out.time_floor[c.id] = between_run_floor(t);
    }
    return out;
}

}  // namespace litbench
