#pragma once
// The history read as series: each case's runs on one device with one set of
// judging settings, the machine's own runs (its anchor times), and the steps
// found in them (history/change_points.hpp). What `history show`, `history
// changes` and the report's trends print.
#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "history/history_store.hpp"

namespace litbench {

struct CaseSeries {
    std::string device_key, settings_key, case_id, family;
    std::vector<CasePoint> points;  // oldest first
};
// `points` as HistoryStore::points orders them, one series per device, settings and case.
std::vector<CaseSeries> case_series(const std::vector<CasePoint>& points);

// The two series of a case a step is looked for in.
enum class SeriesKind { anchor_normalised, ratio };
const char* to_string(SeriesKind kind);

// What changed at the run a step starts.
enum class StepCause { own_source, baseline_source, anchor_source, none };
const char* to_string(StepCause cause);  // "its source changed", ...

struct CaseChange {
    SeriesKind kind = SeriesKind::ratio;
    std::int64_t run = 0;  // the first run of the new level
    std::string date, commit;
    double size = 0, confidence = 0;
    StepCause cause = StepCause::none;
    // Neither changed, and the step starts at a machine event or where the
    // anchor's own level moved: the case moved with the machine (a state
    // that lasted more than one run), not a code change.
    bool machine_event = false;
};
// Steps in both series, the machine's deviation at each run fitted out;
// `machine_event_runs` from machine_events().
std::vector<CaseChange> case_changes(const CaseSeries& series, const std::set<std::int64_t>& machine_event_runs);

// A run whose anchor time is a machine event: off the device's median by more
// than machine_event_threshold (run), or the first run of a step in the
// anchor's level (step).
enum class MachineEventKind { run, step };
const char* to_string(MachineEventKind kind);

struct MachineEvent {
    std::int64_t run = 0;
    std::string date, commit;
    MachineEventKind kind = MachineEventKind::run;
    double deviation = 0;            // anchor over the median (or the new level over the old), minus 1
    double confidence = 0;           // of a step; 1 for a run beyond the threshold
};
// `runs` of one device, oldest first. Each run is judged against the runs
// before it, as its own machine state was at its end (run_spread.hpp).
std::vector<MachineEvent> machine_events(const std::vector<StoredRun>& runs);
std::set<std::int64_t> event_runs(const std::vector<MachineEvent>& events);

nlohmann::json to_json(const CaseChange& change);
nlohmann::json to_json(const MachineEvent& event);
// One point of a series, for show --json and the report's trends.
nlohmann::json to_json(const CasePoint& point, bool machine_event);

}  // namespace litbench
