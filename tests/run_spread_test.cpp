// A run against its machine's history: the machine state's wording and
// threshold, and the across-run interval's coverage of a further run
// (seeded simulation).
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "history/run_spread.hpp"
#include "measure/student_t.hpp"

using namespace litbench;

TEST(StudentT, QuantilesMatchTheTables) {
    EXPECT_NEAR(student_t_quantile(0.95, 1), 12.706, 1e-3);
    EXPECT_NEAR(student_t_quantile(0.95, 2), 4.303, 1e-3);
    EXPECT_NEAR(student_t_quantile(0.95, 4), 2.776, 1e-3);
    EXPECT_NEAR(student_t_quantile(0.99, 10), 3.169, 1e-3);
    EXPECT_NEAR(student_t_two_sided_p(2.228, 10), 0.05, 1e-3);
}

TEST(MachineState, AnAnchorThirteenPercentSlowerThanItsHistoryDiffers) {
    const std::vector<double> earlier = {6.12e6, 6.02e6, 6.05e6, 6.10e6, 6.08e6, 6.00e6, 6.15e6, 6.04e6};
    const MachineState slow = machine_state(6.93e6, earlier);
    EXPECT_TRUE(slow.differs);
    EXPECT_EQ(slow.runs, 8u);
    EXPECT_NE(machine_state_line(slow).find("this machine ran the anchor 14% slower than its median over 8 runs"), std::string::npos)
        << machine_state_line(slow);
    EXPECT_FALSE(machine_state(6.09e6, earlier).differs);
    EXPECT_EQ(machine_state(6.93e6, std::vector<double>{6e6, 6e6}).runs, 0u);  // two runs have no spread to judge by
}

TEST(MachineState, APastMachineEventDoesNotWidenTheSpread) {
    const RunSpread spread = run_spread(std::vector<double>{6.12e6, 6.02e6, 6.93e6});
    EXPECT_LT(spread.spread, 0.03);
    EXPECT_NEAR(spread.median, 6.12e6, 1);
}

TEST(AcrossRuns, ThreeRunsIntervalCoversAFourthRunsRatio) {
    // Between-run spread 2% on the log ratio, each run's own interval far narrower (issue 27).
    std::mt19937 random(4);
    std::normal_distribution<double> between(0, 0.02);
    int covered = 0;
    const int trials = 2000;
    for (int i = 0; i < trials; ++i) {
        std::vector<double> earlier;
        for (int run = 0; run < 3; ++run) earlier.push_back(0.7 * std::exp(between(random)));
        const auto across = across_runs(earlier);
        ASSERT_TRUE(across);
        const double fourth = 0.7 * std::exp(between(random));
        covered += fourth >= across->low && fourth <= across->high;
    }
    EXPECT_GE(covered, 0.93 * trials);  // a 95% prediction interval
    EXPECT_LE(covered, 0.97 * trials);  // and not wider than it says
    EXPECT_FALSE(across_runs(std::vector<double>{0.7, 0.71}));
}

TEST(MachineState, ABusyStretchIsJudgedAgainstTheUsualStateAndALastingOneBecomesIt) {
    // Two quiet runs, a busy pair 54% slower, a quiet one; then the machine
    // moves for good: 20% slower from the seventh run on.
    const std::vector<double> anchors = {7.8, 7.6, 7.8, 12.0, 12.0, 7.7, 9.4, 9.3, 9.4, 9.4};
    const MachineHistory h = machine_history(anchors);
    ASSERT_EQ(h.states.size(), anchors.size());
    std::vector<bool> events;
    for (const MachineState& s : h.states) events.push_back(s.differs);
    EXPECT_EQ(events, (std::vector<bool>{false, false, false, true, true, false, true, true, true, false}));
    EXPECT_NEAR(h.states[4].deviation, 12.0 / 7.8 - 1, 1e-9);  // not against a median dragged up by the first busy run
    EXPECT_EQ(h.usual, (std::vector<double>{9.4, 9.3, 9.4, 9.4}));
}

// The second sentinel (issue 27): a loaded run whose anchor stayed within its
// spread while 25 of its 124 ratios fell outside their intervals over runs.
TEST(MachineState, RatiosOutsideTheirIntervalsFarMoreOftenThanChanceAreAStateOfTheirOwn) {
    MachineState loaded = machine_state(8.757e6, std::vector<double>{9.028e6, 9.620e6, 9.473e6, 5.556e6});
    EXPECT_FALSE(loaded.anchor_differs);
    judge_ratios(loaded, 124, 25);
    EXPECT_TRUE(loaded.ratios_differ);
    EXPECT_TRUE(loaded.differs);
    EXPECT_NE(machine_state_line(loaded).find("25 of its 124 ratios fell outside their 95% intervals over runs (6.2 expected)"),
              std::string::npos)
        << machine_state_line(loaded);
    MachineState quiet = machine_state(9.473e6, std::vector<double>{5.556e6, 9.028e6, 9.620e6});
    judge_ratios(quiet, 124, 11);  // the quiet fourth run: P(X >= 11) = 4%, above 1%
    EXPECT_FALSE(quiet.ratios_differ);
    EXPECT_FALSE(quiet.differs);
}

TEST(MachineState, TheBinomialTailIsExact) {
    EXPECT_DOUBLE_EQ(binomial_upper_tail(10, 0, 0.05), 1.0);
    EXPECT_NEAR(binomial_upper_tail(2, 2, 0.05), 0.0025, 1e-15);
    EXPECT_NEAR(binomial_upper_tail(2, 1, 0.05), 1 - 0.95 * 0.95, 1e-15);
    EXPECT_LT(binomial_upper_tail(124, 25, 0.05), 1e-6);
}
