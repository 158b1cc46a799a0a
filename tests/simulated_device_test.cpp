// The measurement decisions on a simulated fast GPU (simulated_device.hpp),
// one test per way issue 28 found they would give wrong numbers on a first
// GPU run: cheap cases bound by the CPU's submission, glFinish latency
// against short trial batches, clocks that boost after busy time, an anchor
// nobody checked, threaded drivers. Seeded, no timing of this machine.
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "measure/case_work.hpp"
#include "measure/timer_calibration.hpp"
#include "run/calibration_facts.hpp"
#include "simulated_device.hpp"

using namespace litbench;
using litbench::testing::SimulatedCase;
using litbench::testing::SimulatedDevice;

namespace {

// A discrete GPU whose plain timer agreed on the calibration pass.
TimerDecision validated_device() { return {.mode = TimerMode::plain, .agreement = 0.98, .reason = "validated"}; }

GroupPlan plan(std::vector<SimulatedCase>& members, SimulatedCase& anchor,
               const TimerDecision& timer = validated_device()) {
    std::vector<CaseProbe*> probes;
    for (SimulatedCase& c : members) probes.push_back(&c);
    return plan_group(timer, probes, anchor, {});
}

}  // namespace

// Risk 1: 100 us of submission a frame, 5 us of GPU work a draw. The timer
// reads about the submission, so a rule computed from one reading
// (ceil(2 * submit / timed), about 2) left the GPU 90% idle.
TEST(SimulatedDevice, ACpuBoundCaseGetsWorkUntilItsTimeScalesWithIt) {
    SimulatedDevice device;
    SimulatedCase c(device, 100e3, 5e3);
    const CaseWork work = raise_work_until_it_scales(c, TimerMode::plain, {});
    EXPECT_FALSE(work.submission_bound);
    EXPECT_EQ(work.draws_per_frame, 32);
    EXPECT_EQ(c.draws_per_frame(), 32);
    EXPECT_GE(c.gpu_share(), 0.9) << "the GPU's work must set the time";
}

TEST(SimulatedDevice, AGpuBoundCaseKeepsOneDrawPerFrame) {
    SimulatedDevice device;
    SimulatedCase c(device, 10e3, 500e3);
    const CaseWork work = raise_work_until_it_scales(c, TimerMode::plain, {});
    EXPECT_EQ(work.draws_per_frame, 1);
    EXPECT_FALSE(work.submission_bound);
    ASSERT_EQ(work.steps.size(), 2u);
}

// Fixed costs that no amount of shading work outgrows within the cap: the
// case is said to be submission-bound instead of being given a number that
// looks like shader cost.
TEST(SimulatedDevice, ACaseWhoseTimeNeverScalesIsSubmissionBound) {
    SimulatedDevice device;
    SimulatedCase c(device, 100e3, 0.1e3);
    const CaseWork work = raise_work_until_it_scales(c, TimerMode::plain, {});
    EXPECT_TRUE(work.submission_bound);
    EXPECT_EQ(work.draws_per_frame, 1);
    EXPECT_EQ(work.steps.back().draws, WorkSettings{}.max_draws_per_frame);
}

// Risk 2: 300 us of glFinish round trip against frames of 30 us. Trial
// batches of about 1 ms read gpu/wall under 0.85 and put the group on the
// wall clock; batches sized to 10 ms of wall time agree.
TEST(SimulatedDevice, ClockCheckTrialsOutlastGlFinishLatency) {
    SimulatedDevice device{.finish_latency_ns = 300e3};
    std::vector<SimulatedCase> members{{device, 5e3, 30e3}, {device, 5e3, 40e3}};
    SimulatedCase anchor(device, 5e3, 50e3);
    const GroupPlan p = plan(members, anchor);
    EXPECT_EQ(p.clock.mode, TimerMode::plain) << p.clock.reason;
    EXPECT_EQ(p.draws_per_frame, 1);
}

// Risk 2, the other half: a hardware device whose timer failed times on the
// wall clock, where CPU-boundness was never looked for.
TEST(SimulatedDevice, AGroupOnTheWallClockStillEscapesSubmission) {
    SimulatedDevice device;
    std::vector<SimulatedCase> members{{device, 100e3, 5e3}, {device, 100e3, 6e3}};
    SimulatedCase anchor(device, 5e3, 500e3);
    const GroupPlan p = plan(members, anchor, {.mode = TimerMode::wall, .agreement = 1, .reason = "no timer"});
    EXPECT_EQ(p.clock.mode, TimerMode::wall);
    EXPECT_EQ(p.draws_per_frame, 32);
    for (const SimulatedCase& c : members) EXPECT_EQ(c.draws_per_frame(), 32) << "one draws per frame for the whole group";
}

// Risk 4: a clock at half speed until the GPU has been busy for 100 ms. The
// group's check used to run straight after compiling; now the GPU is kept
// busy by time first, and no timed trial sees the idle clock.
TEST(SimulatedDevice, TheGroupIsCheckedOnAClockThatHasBoosted) {
    SimulatedDevice device{.idle_speed = 0.5, .boost_after_ns = 100e6};
    std::vector<SimulatedCase> members{{device, 5e3, 200e3}, {device, 5e3, 250e3}};
    SimulatedCase anchor(device, 5e3, 300e3);
    plan(members, anchor);
    EXPECT_TRUE(device.boosted());
    EXPECT_EQ(device.timed_trials_unboosted, 0);
}

// Risk 4: warm-up by time, not by a count of fenced frames (ten frames of
// 20 us are 0.2 ms of work).
TEST(SimulatedDevice, KeepingBusyIsByTimeNotByFrameCount) {
    SimulatedDevice device{.idle_speed = 0.5, .boost_after_ns = 100e6};
    SimulatedCase c(device, 2e3, 20e3);
    EXPECT_GE(keep_busy({&c}, 0.2), 0.2);
    EXPECT_TRUE(device.boosted());
    EXPECT_EQ(keep_busy({&c}, 0), 0) << "a software renderer's setting: no extra work";
}

// Risk 6: the anchor's frame is checked with every group: a timer that does
// not cover it puts the group on the wall clock, as a member would.
TEST(SimulatedDevice, AnAnchorTheTimerDoesNotCoverPutsTheGroupOnTheWallClock) {
    SimulatedDevice device;
    std::vector<SimulatedCase> members{{device, 5e3, 200e3}};
    SimulatedCase anchor(device, 5e3, 200e3);
    anchor.timer_covers = 0.5;
    const GroupPlan p = plan(members, anchor);
    EXPECT_EQ(p.clock.mode, TimerMode::wall) << p.clock.reason;
}

// Risk 6: a cheap anchor is given work like any case, and the group's
// check leaves its draws per frame as the run decided them.
TEST(SimulatedDevice, ACheapAnchorIsRaisedLikeAnyCase) {
    SimulatedDevice device;
    SimulatedCase anchor(device, 100e3, 10e3);
    const CaseWork work = raise_work_until_it_scales(anchor, TimerMode::plain, {});
    EXPECT_EQ(work.draws_per_frame, 16);
    std::vector<SimulatedCase> members{{device, 5e3, 200e3}};
    plan(members, anchor);
    EXPECT_EQ(anchor.draws_per_frame(), 16);
    EXPECT_GE(anchor.gpu_share(), 0.9);
}

// Risk 7: under a threaded driver the CPU clock around the draw calls reads
// their marshalling, so the submission-share rule sees no CPU-bound case;
// the scaling check reads only the timed frame and still finds it.
TEST(SimulatedDevice, AThreadedDriverHidesSubmissionFromTheCpuClockNotFromTheScalingCheck) {
    SimulatedDevice device{.threaded = true};
    SimulatedCase c(device, 100e3, 5e3);
    const double timed = timed_ns_per_frame(c, TimerMode::plain, WorkSettings{}.check_batch_s);
    EXPECT_FALSE(is_cpu_bound(TimerMode::plain, c.measured_submit_ns(), timed));
    EXPECT_EQ(raise_work_until_it_scales(c, TimerMode::plain, {}).draws_per_frame, 32);
}

// Risk 9: the ladder each member climbed is kept, and goes into the results' context.
TEST(SimulatedDevice, TheWorkLadderIsKeptAsCalibrationFacts) {
    SimulatedDevice device;
    std::vector<SimulatedCase> members{{device, 100e3, 5e3}, {device, 100e3, 0.1e3}};
    SimulatedCase anchor(device, 5e3, 500e3);
    CalibrationFacts facts;
    facts.groups["g"] = plan(members, anchor);
    const GroupPlan& p = facts.groups["g"];
    ASSERT_EQ(p.members.size(), 2u);
    EXPECT_EQ(p.members[0].steps.size(), 7u);  // 1, 2, ..., 64: 64 doubled 32's time
    EXPECT_TRUE(p.submission_bound) << "the second member never scales";
    const nlohmann::json j = to_json(facts);
    EXPECT_EQ(j["groups"]["g"]["draws_per_frame"], 32);
    EXPECT_EQ(j["groups"]["g"]["submission_bound"], true);
    EXPECT_EQ(j["groups"]["g"]["members"][0]["steps"].size(), 7u);
    EXPECT_TRUE(j["device"].is_null()) << "no device calibration was given";
    EXPECT_EQ(j["timing_target"], "RGBA32F");
    EXPECT_EQ(j["scored_target"], "RGBA32F");
    EXPECT_EQ(groups_where(facts, [](const GroupPlan& g) { return g.submission_bound; }), std::vector<std::string>{"g"});
    const std::vector<std::string> warnings = calibration_warnings(facts);
    ASSERT_EQ(warnings.size(), 2u) << "submission-bound, and so not scaling with its pixels";
    EXPECT_EQ(warnings[0].rfind("1 groups submission-bound (fixed costs dominate; variants look alike by construction): g", 0), 0u);
}

// The shading-bound check: a frame whose time is its pixels' shading takes
// about 4 times a quarter of it; one whose vertices set the time does not,
// and its group is said not to be shading-bound (glmark2's trap: shading
// variants compared where shading is not what costs).
TEST(SimulatedDevice, AGroupWhoseTimeIsNotItsPixelsIsNotShadingBound) {
    SimulatedDevice device;
    std::vector<SimulatedCase> pixels{{device, 5e3, 400e3}}, vertices{{device, 5e3, 20e3, 400e3}};
    SimulatedCase anchor(device, 5e3, 400e3);
    const GroupPlan shaded = plan(pixels, anchor);
    EXPECT_TRUE(shaded.shading_bound);
    EXPECT_NEAR(shaded.members[0].pixel_scaling, 4, 0.2);
    const GroupPlan vertex_bound = plan(vertices, anchor);
    EXPECT_FALSE(vertex_bound.shading_bound);
    EXPECT_LT(vertex_bound.members[0].pixel_scaling, 1.1);
}

// Issue 29: a timer coarser than the batch (here 1 s steps against 10 ms
// batches) reads 0 ns. Divided by it a ratio is infinite; it is a timer
// failure, reported with the case and the clock, not a decision made on 0.
TEST(SimulatedDevice, ATimerThatReadsZeroIsATimerFailureNamingTheCaseAndTheClock) {
    SimulatedDevice device{.query_resolution_ns = 1e9};
    SimulatedCase c(device, 10e3, 500e3);
    c.id = "f/v@s/lights=4";
    try {
        raise_work_until_it_scales(c, TimerMode::plain, {});
        ADD_FAILURE() << "a work ladder climbed on readings of 0 ns";
    } catch (const DeviceError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("timer failure on f/v@s/lights=4: the gl-timer clock read 0 ns"), std::string::npos) << message;
        EXPECT_NE(message.find("lasted 10 ms of wall time"), std::string::npos) << message;
        EXPECT_NE(message.find("--device"), std::string::npos) << message;
    }
    // The clock check is where a timer is judged, not a failure: reading 0
    // there, it does not agree, and the group is timed on the wall clock.
    std::vector<SimulatedCase> members{{device, 5e3, 200e3}};
    SimulatedCase anchor(device, 5e3, 200e3);
    EXPECT_EQ(plan(members, anchor).clock.mode, TimerMode::wall);
}
