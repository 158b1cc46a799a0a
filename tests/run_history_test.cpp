// What the history tells a run and compare, from a real SQLite file of runs
// with the truth known: the floors compare takes from it and what they leave out.
#include <cmath>

#include <gtest/gtest.h>

#include "history/run_history.hpp"
#include "history/run_spread.hpp"
#include "measure/student_t.hpp"
#include "synthetic_run.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

// The baseline's anchor-normalised time in four quiet runs.
const double quiet_base_anchor[] = {2.0, 2.02, 1.99, 2.01};

void add_quiet_runs(HistoryStore& store) {
    for (int i = 0; i < 4; ++i) store.append(lt::synthetic_run({.index = i, .base_anchor = quiet_base_anchor[i]}), "quiet");
}

double expected_floor() {
    const RunSpread s = run_spread(quiet_base_anchor);
    return std::expm1(student_t_quantile(0.95, 3) * std::sqrt(2.0) * s.spread);
}

}  // namespace

TEST(RunHistory, CompareFloorsAreTheTIntervalOfTwoRunsDifferenceFromTheHistorysSpread) {
    HistoryStore store(lt::temporary_folder("run-history-floor") / "h.sqlite");
    add_quiet_runs(store);
    const RunResults before = lt::synthetic_run({.index = 10}), after = lt::synthetic_run({.index = 11});
    const HistorySpreads spreads = history_spreads(store, before, after);
    ASSERT_TRUE(spreads.anchor_floor.contains("f/base@s"));
    EXPECT_NEAR(spreads.anchor_floor.at("f/base@s"), expected_floor(), 1e-9);
    EXPECT_GT(spreads.anchor_floor.at("f/base@s"), 0.02);  // 4.5 spreads of 0.7%: wider than three of them
    EXPECT_EQ(spreads.machine_runs, 4u);
}

TEST(RunHistory, MachineEventsAndOtherAnchorsDoNotWidenTheFloors) {
    HistoryStore store(lt::temporary_folder("run-history-left-out") / "h.sqlite");
    add_quiet_runs(store);
    store.append(lt::synthetic_run({.index = 4, .anchor_ns = 7.5e6, .base_anchor = 1.4}), "loaded");       // a machine event
    store.append(lt::synthetic_run({.index = 5, .base_anchor = 3.0, .anchor_hash = "edited"}), "other");  // another anchor workload
    const HistorySpreads spreads = history_spreads(store, lt::synthetic_run({.index = 10}), lt::synthetic_run({.index = 11}));
    EXPECT_NEAR(spreads.anchor_floor.at("f/base@s"), expected_floor(), 1e-9);
    EXPECT_EQ(spreads.machine_runs, 4u);
}
