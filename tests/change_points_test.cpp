// The change-point scan on series with the truth known (seeded simulation, no
// timing): a code change is a step that stays; a machine event moves every
// case of a run, each by its own amount, and is not a step.
#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "history/change_points.hpp"
#include "measure/statistics.hpp"

using namespace litbench;

namespace {

struct SimulatedSeries {
    std::vector<double> logs, machine;
    std::size_t step_at = 0;  // 0: no step
};

// 30 runs; each run is, with probability 0.3, in a machine state 0 to 15%
// slower, which moves this case by k times that (k from -1.5 to 1.5: the
// anchor-normalised ratios of issue 27 moved up to 1.5 times the anchor);
// 1% noise between runs; a 3% step from a random run on where `stepped`.
SimulatedSeries simulate(std::mt19937& random, bool stepped) {
    std::uniform_real_distribution<double> unit(0, 1), shift(0, 0.15), response(-1.5, 1.5);
    std::normal_distribution<double> noise(0, 0.01), anchor_noise(0, 0.002);
    std::uniform_int_distribution<std::size_t> start(3, 26);
    SimulatedSeries s;
    const double k = response(random);
    s.step_at = stepped ? start(random) : 0;
    std::vector<double> anchors;
    for (std::size_t run = 0; run < 30; ++run) {
        const double state = unit(random) < 0.3 ? std::log1p(shift(random)) : 0;
        anchors.push_back(state + anchor_noise(random));
        s.logs.push_back(k * state + noise(random) + (stepped && run >= s.step_at ? std::log(1.03) : 0));
    }
    const double usual = median(anchors);
    for (const double a : anchors) s.machine.push_back(a - usual);
    return s;
}

}  // namespace

TEST(ChangePoints, FindsAThreePercentStepAndClaimsNoneWhereTheMachineAloneMoved) {
    std::mt19937 random(27);
    int stepped = 0, found = 0, unstepped = 0, claimed = 0;
    for (int i = 0; i < 200; ++i) {
        const SimulatedSeries s = simulate(random, i % 2 == 1);
        const std::vector<ChangePoint> changes = find_change_points(s.logs, s.machine);
        if (s.step_at == 0) {
            ++unstepped;
            claimed += !changes.empty();
            continue;
        }
        ++stepped;
        found += std::ranges::any_of(changes, [&](const ChangePoint& c) {
            return (c.index > s.step_at ? c.index - s.step_at : s.step_at - c.index) <= 1;
        });
    }
    EXPECT_GE(found, 0.9 * stepped) << found << " of " << stepped << " steps found within one run";
    EXPECT_LE(claimed, 0.05 * unstepped) << claimed << " of " << unstepped << " unstepped series claimed a step";
}

TEST(ChangePoints, WithoutTheMachineFittedOutTheStepsDrownInItsEvents) {
    // The same simulation read without the runs' anchor deviations: a machine
    // event moves the case by up to 22%, which hides a 3% step. The test above
    // passes because the scan fits the machine out, not because the series are easy.
    std::mt19937 random(27);
    int stepped = 0, found = 0;
    for (int i = 0; i < 200; ++i) {
        const SimulatedSeries s = simulate(random, i % 2 == 1);
        if (s.step_at == 0) continue;
        ++stepped;
        found += std::ranges::any_of(find_change_points(s.logs, {}), [&](const ChangePoint& c) {
            return (c.index > s.step_at ? c.index - s.step_at : s.step_at - c.index) <= 1;
        });
    }
    EXPECT_LT(found, 0.9 * stepped) << found << " of " << stepped;
}

TEST(ChangePoints, SixRunsWithALoadedOneFindTheStepAtTheFourth) {
    // Run 2 (from 0) had a CPU-bound process beside it: the anchor 50% slower, this case 25% faster relative to it.
    const std::vector<double> machine = {0.0, 0.004, std::log(1.5), -0.003, 0.002, -0.001};
    std::vector<double> stepped, flat;
    for (std::size_t run = 0; run < 6; ++run) {
        const double noise = 0.004 * std::sin(7.0 * static_cast<double>(run));
        const double load = run == 2 ? std::log(0.75) : 0;
        flat.push_back(std::log(0.7) + load + noise);
        stepped.push_back(flat.back() + (run >= 3 ? std::log(1.05) : 0));
    }
    const std::vector<ChangePoint> changes = find_change_points(stepped, machine);
    ASSERT_EQ(changes.size(), 1u);
    EXPECT_EQ(changes[0].index, 3u);
    EXPECT_NEAR(changes[0].size, 0.05, 0.01);
    EXPECT_TRUE(find_change_points(flat, machine).empty());
}
