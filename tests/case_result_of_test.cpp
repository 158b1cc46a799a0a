// A member's numbers from its group's samples alone (run/case_result_of.hpp):
// no GL context, no renderer, only what the sampler recorded.
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "run/case_result_of.hpp"

using namespace litbench;

namespace {

// `rounds` per visit of a member whose frame takes `ns`, with 1% noise.
MemberSamples member_of(double ns, int visits, int rounds, std::mt19937& random) {
    std::lognormal_distribution<double> noise(0.0, 0.01);
    MemberSamples m;
    for (int v = 0; v < visits; ++v)
        for (int r = 0; r < rounds; ++r) m.ns_per_frame.push_back(ns * noise(random)), m.visit_of.push_back(v);
    m.frames_per_sample = 2;
    return m;
}

// A baseline, a member 0.8 times its time, and the anchor taking twice the baseline's, each frame 4 scene draws.
GroupSamples three_visits(StopReason last_visit) {
    std::mt19937 random(7);
    GroupSamples s;
    s.members = {member_of(8e6, 3, 20, random), member_of(6.4e6, 3, 20, random), member_of(4e6, 3, 20, random)};
    s.visit_decisions = {{StopReason::converged, 0.01}, {StopReason::converged, 0.01}, {last_visit, 0.05}};
    return s;
}

}  // namespace

TEST(CaseResultOf, RatiosAndTimesPerSceneDrawComeFromTheSamplesAlone) {
    const GroupSamples samples = three_visits(StopReason::converged);
    const GroupMeasurement group{.samples = &samples, .baseline = 0, .draws_per_frame = 4, .anchor_draws_per_frame = 1,
                                 .max_noise = 0.05};
    const CaseResult member = case_result_of(CaseResult{.id = "f/m@s"}, group, 1);
    EXPECT_EQ(member.id, "f/m@s") << "what the run described stays";
    EXPECT_NEAR(member.median_ns, 6.4e6 / 4, 0.02 * 6.4e6 / 4) << "a time per scene draw";
    EXPECT_NEAR(member.ratio, 0.8, 0.01);
    EXPECT_LT(member.ratio_low, 0.8 * 1.002);
    EXPECT_GT(member.ratio_high, 0.8 * 0.998);
    EXPECT_EQ(member.ratio_df, 2) << "three visits, two degrees of freedom";
    ASSERT_TRUE(member.anchor);
    EXPECT_NEAR(member.anchor->ratio, (6.4e6 / 4) / 4e6, 0.01) << "the anchor's own draws per frame";
    EXPECT_EQ(member.samples_ns.size(), 60u);
    EXPECT_EQ(member.stop_reason, StopReason::converged);
    EXPECT_FALSE(member.noisy);
    const CaseResult baseline = case_result_of(CaseResult{.id = "f/b@s"}, group, 0);
    EXPECT_EQ(baseline.ratio, 1) << "the baseline against itself";
    EXPECT_TRUE(baseline.ratio_blocks.empty());
}

TEST(CaseResultOf, AVisitThatTimedOutAndATightMaxNoiseAreWhatTheCaseSays) {
    const GroupSamples samples = three_visits(StopReason::timed_out);
    const GroupMeasurement group{.samples = &samples, .baseline = 0, .max_noise = 1e-6};
    const CaseResult member = case_result_of(CaseResult{}, group, 1);
    EXPECT_EQ(member.stop_reason, StopReason::timed_out) << "converged only where every visit converged";
    EXPECT_TRUE(member.noisy) << "its ratio's interval is wider than --max-noise";
}
