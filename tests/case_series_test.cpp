// A case's series read for steps: what is a code change and what moved with
// the machine, from series with the truth known.
#include <cmath>

#include <gtest/gtest.h>

#include "history/case_series.hpp"

using namespace litbench;

namespace {

// Seven runs: the first two on a busy machine (the anchor 7.3 ms), then
// quiet (4.3 ms), the last with a CPU-bound process beside it (8.25 ms);
// the case's ratio moves 10% at the third run and stays, the load of the
// last run leaves it be.
CaseSeries busy_start(bool source_changes_there) {
    CaseSeries s{.case_id = "f/m@s"};
    const double anchors[] = {7.3, 7.2, 4.3, 4.3, 4.35, 4.3, 8.25};
    for (int i = 0; i < 7; ++i) {
        const double ratio = (i >= 2 ? 0.88 : 0.8) * (1 + 0.002 * std::sin(5.0 * i));
        s.points.push_back({.run = i + 1, .source_hash = source_changes_there && i >= 2 ? "m2" : "m", .ratio = ratio,
                            .anchor_ratio = 1.5, .run_anchor_ns = anchors[i] * 1e6});
    }
    return s;
}

}  // namespace

TEST(CaseSeries, AStepWhereTheAnchorsOwnLevelMovedIsTheMachines) {
    const std::vector<CaseChange> changes = case_changes(busy_start(false), {});
    ASSERT_EQ(changes.size(), 1u);
    EXPECT_EQ(changes[0].run, 3);
    EXPECT_EQ(changes[0].cause, StepCause::none);
    EXPECT_TRUE(changes[0].machine_event);
}

TEST(CaseSeries, AStepWhereItsSourceChangedIsACodeChangeWhateverTheMachine) {
    const std::vector<CaseChange> changes = case_changes(busy_start(true), {});
    ASSERT_EQ(changes.size(), 1u);
    EXPECT_EQ(changes[0].cause, StepCause::own_source);
    EXPECT_FALSE(changes[0].machine_event);
}
