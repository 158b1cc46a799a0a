// The clock decisions, on what drivers would report: no GPU is needed to
// test what litbench does with a validated timer, a deferring driver like
// llvmpipe, a broken timer, or a CPU-bound case.
#include <vector>

#include <gtest/gtest.h>

#include "measure/timer_calibration.hpp"
#include "measure/timer_mode.hpp"
#include "draw/render_case.hpp"
#include "test_support.hpp"

using namespace litbench;

namespace {

std::vector<TimerTrial> trials(TimerMode mode, double gpu_ns, double wall_ns) {
    return {{mode, gpu_ns, wall_ns}, {mode, gpu_ns * 1.01, wall_ns}, {mode, gpu_ns * 0.99, wall_ns}};
}

PreparedCase small_perfragment_case() {
    return prepare_case(litbench::testing::catalogue(), litbench::testing::data(), litbench::testing::context().info().limits,
                        {.scene = "perfragment", .width = 160, .height = 120});
}

// A discrete GPU: the plain timer agrees on the calibration pass.
TimerDecision validated_device() { return decide_timer_mode(trials(TimerMode::plain, 9.5e6, 10e6)); }

}  // namespace

TEST(TimerCalibration, ACostThatDoublesWallTimeIsGpuBound) {
    EXPECT_TRUE(grew_with_cost(2e6, 3.9e6));
    EXPECT_FALSE(grew_with_cost(2e6, 2.4e6));   // submission and latency, not GPU work
    EXPECT_FALSE(grew_with_cost(0.2e6, 0.4e6));  // too short to tell from timer resolution
}

TEST(TimerCalibration, AValidatedDeviceTimesGroupsWhoseMembersAgree) {
    const TimerDecision device = validated_device();
    ASSERT_EQ(device.mode, TimerMode::plain);
    const TimerDecision group = group_clock(device, {trials(TimerMode::plain, 4.8e6, 5e6), trials(TimerMode::plain, 2.9e6, 3e6)});
    EXPECT_EQ(group.mode, TimerMode::plain);
}

// llvmpipe-like: the timer covers the rasteriser threads only, so a member
// whose vertex work runs on the calling thread reads far below its wall time.
TEST(TimerCalibration, AMemberTheTimerDoesNotCoverPutsItsGroupOnTheWallClock) {
    const TimerDecision group = group_clock(validated_device(), {trials(TimerMode::plain, 4.8e6, 5e6), trials(TimerMode::plain, 1e6, 5e6)});
    EXPECT_EQ(group.mode, TimerMode::wall);
    EXPECT_NE(group.reason.find("0.200"), std::string::npos) << group.reason;
}

TEST(TimerCalibration, ABrokenTimerIsNeverTrusted) {
    const TimerDecision device = decide_timer_mode(trials(TimerMode::plain, 0, 10e6));
    EXPECT_EQ(device.mode, TimerMode::wall);
    EXPECT_EQ(group_clock(device, {trials(TimerMode::plain, 5e6, 5e6)}).mode, TimerMode::wall);
}

// Under a GPU timer that counts the GPU's wait for commands, a case whose
// submission is most of its frame reports the CPU's cost as shader cost
// (the work raised to escape it: simulated_device_test.cpp).
TEST(TimerCalibration, ACaseWhoseSubmissionIsMostOfItsFrameIsCpuBound) {
    EXPECT_TRUE(is_cpu_bound(TimerMode::plain, 0.9e6, 1e6));
    EXPECT_FALSE(is_cpu_bound(TimerMode::plain, 0.1e6, 1e6));
    // The wall clock holds submission either way: this test cannot tell.
    EXPECT_FALSE(is_cpu_bound(TimerMode::wall, 0.9e6, 1e6));
}

// Several draws per frame repeat each mesh on the same depth: the GPU does
// more work and the picture does not change by one bit.
TEST(TimerCalibration, SeveralDrawsPerFrameLeaveTheImageUnchanged) {
    const PreparedCase prepared = small_perfragment_case();
    CaseRenderer renderer(litbench::testing::context(), prepared);
    renderer.draw_batch(1);
    const Image once = renderer.read();
    renderer.set_draws_per_frame(3);
    renderer.draw_batch(1);
    const Image thrice = renderer.read();
    ASSERT_EQ(once.pixels.size(), thrice.pixels.size());
    EXPECT_EQ(once.pixels, thrice.pixels);
}

// Issue 28, risk 10: a GPU times into RGBA8, so that 128-bit pixels do not
// set a cheap shader's time; the frame scored against the reference is
// drawn into RGBA32F, the same as a renderer that never left it.
TEST(TimerCalibration, AFrameTimedIntoRgba8IsScoredInRgba32f) {
    const PreparedCase prepared = small_perfragment_case();
    CaseRenderer floats(litbench::testing::context(), prepared);
    floats.draw_batch(1);
    const Image reference = floats.read();
    CaseRenderer timed(litbench::testing::context(), prepared, nullptr, allocate_buffers(prepared, ColourFormat::rgba8));
    timed.draw_batch(2);
    EXPECT_NE(timed.read().pixels, reference.pixels) << "RGBA8 holds 8 bits a channel";
    timed.set_target(std::make_shared<const RenderTarget>(160, 120));
    timed.draw_batch(1);
    EXPECT_EQ(timed.read().pixels, reference.pixels);
}
