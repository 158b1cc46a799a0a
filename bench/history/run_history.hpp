#pragma once
// What the history tells a run, and compare, about the machine and each case,
// from the runs it holds (history/history_store.hpp).
#include <string>

#include "history/history_store.hpp"
#include "results/compare_runs.hpp"

namespace litbench {

// Before a run is stored: context["history"] gets the file, the device's
// earlier runs and this run's machine state (run_spread.hpp); each case with
// at least 3 earlier runs of the same code gets its across-run interval, and
// is marked as measured in that machine state where its ratio fell outside
// it while the state differs.
void judge_against_history(const HistoryStore& store, RunResults& results);

// After it is stored: per family, each case's ratio over the device's last
// runs with the same settings (intervals, steps found, machine events), for
// the report; context["history"]["trends"].
nlohmann::json history_trends(const HistoryStore& store, const RunResults& results);

// compare's floors from the history of the after run's device: the spread of
// each case's anchor-normalised and absolute time over runs of the before
// run's code, and the machine event threshold of its anchor; runs that were
// machine events left out.
HistorySpreads history_spreads(const HistoryStore& store, const RunResults& before, const RunResults& after);

}  // namespace litbench
