// The warm-up rule (measure/group_sampler.hpp): a renderer is warmed up once
// it has drawn at least two frames and the last two are each within 15% of
// the fastest frame it has drawn; warm_up draws single fenced frames until
// then, or until its frame cap, its time cap or a quarter of the visit's
// timeout. Each series's answer below is worked out from that rule by hand.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "draw/render_case.hpp"
#include "measure/group_sampler.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

// `n` frames from `first_ns`, each `factor` times the one before.
std::vector<double> geometric(double first_ns, double factor, int n) {
    std::vector<double> frames;
    for (int i = 0; i < n; ++i) frames.push_back(first_ns * std::pow(factor, i));
    return frames;
}

std::vector<double> first(const std::vector<double>& frames, std::size_t n) { return {frames.begin(), frames.begin() + n}; }

}  // namespace

TEST(WarmUp, TwoFramesAreTheFewestThatCanBeWarmedUp) {
    EXPECT_FALSE(warmed_up({}));
    EXPECT_FALSE(warmed_up({4e6}));
    EXPECT_TRUE(warmed_up({4e6, 4e6})) << "two agreeing frames suffice, whatever the frame time";
    EXPECT_TRUE(warmed_up({150e6, 150e6}));
}

// Compiles and first touches make the first frames slow; from the fifth
// frame the last two (4.1 and 4.0 ms) are within 15% of the fastest (4.0 ms).
// At four frames the fastest is 4.1 ms and 5 ms is 22% over it.
TEST(WarmUp, ASeriesThatSettlesIsWarmedUpFromItsFirstTwoSettledFrames) {
    const std::vector<double> frames{20e6, 9e6, 5e6, 4.1e6, 4.0e6, 4.2e6};
    for (std::size_t n = 0; n < 5; ++n) EXPECT_FALSE(warmed_up(first(frames, n))) << n << " frames";
    for (std::size_t n = 5; n <= frames.size(); ++n) EXPECT_TRUE(warmed_up(first(frames, n))) << n << " frames";
}

// A falling series's fastest frame is its last, so it is warmed up when the
// frame before is within 15% of it: 1/0.8 = 1.25 never is, 1/0.9 = 1.11 always.
TEST(WarmUp, ASeriesStillFallingFastIsNotWarmedUp) {
    const std::vector<double> falling_20_percent = geometric(40e6, 0.8, 30);
    for (std::size_t n = 0; n <= falling_20_percent.size(); ++n) EXPECT_FALSE(warmed_up(first(falling_20_percent, n))) << n << " frames";
    const std::vector<double> falling_10_percent = geometric(40e6, 0.9, 30);
    for (std::size_t n = 2; n <= falling_10_percent.size(); ++n) EXPECT_TRUE(warmed_up(first(falling_10_percent, n))) << n << " frames";
}

TEST(WarmUp, FifteenPercentOverTheFastestIsTheEdge) {
    EXPECT_TRUE(warmed_up({4e6, 4e6 * 1.149, 4e6 * 1.149}));
    EXPECT_FALSE(warmed_up({4e6, 4e6 * 1.151, 4e6}));
    EXPECT_FALSE(warmed_up({4e6, 4e6, 4e6 * 1.151}));
}

// A slow spike holds warm-up back while it is one of the last two frames,
// and not after.
TEST(WarmUp, ASingleSlowSpikeDelaysItByTwoFrames) {
    EXPECT_TRUE(warmed_up({4e6, 4e6, 4e6}));
    EXPECT_FALSE(warmed_up({4e6, 4e6, 4e6, 9e6}));
    EXPECT_FALSE(warmed_up({4e6, 4e6, 4e6, 9e6, 4e6}));
    EXPECT_TRUE(warmed_up({4e6, 4e6, 4e6, 9e6, 4e6, 4e6}));
}

// The fastest frame ever drawn is the bar: one frame far faster than the
// rest (a glitch of the clock) keeps every later pair of ordinary frames
// from being warmed up, so only the caps end such a warm-up.
TEST(WarmUp, ASingleFastSpikeRaisesTheBarForEveryLaterFrame) {
    std::vector<double> frames{5e6, 5e6, 2e6};
    for (int i = 0; i < 20; ++i) {
        frames.push_back(5e6);
        EXPECT_FALSE(warmed_up(frames)) << frames.size() << " frames";
    }
}

namespace {

// Caps that a small case never reaches before it is warmed up.
SamplingSettings generous_caps() {
    SamplingSettings s;
    s.warmup_max_batches = 200;
    s.warmup_max_s = 60;
    s.stopping.timeout_s = 1000;
    return s;
}

// A small case on the real driver, its first frame (the compile and first
// touch, which warm_up's caller draws) already drawn.
struct SmallCase {
    PreparedCase prepared = prepare_case(lt::catalogue(), lt::data(), lt::context().info().limits,
                                         {.scene = "perfragment", .width = 96, .height = 72});
    CaseRenderer renderer{lt::context(), prepared};
    SmallCase() { renderer.draw_batch(1); }
};

}  // namespace

TEST(WarmUp, StopsAtTheFirstFrameThatWarmsItUp) {
    const SmallCase small;
    const SamplingSettings settings = generous_caps();
    const std::vector<double> frames = warm_up(small.renderer, settings);
    ASSERT_FALSE(frames.empty());
    for (std::size_t n = 0; n < frames.size(); ++n) EXPECT_FALSE(warmed_up(first(frames, n))) << "warmed up at " << n << " frames, went on";
    EXPECT_TRUE(warmed_up(frames) || static_cast<int>(frames.size()) == settings.warmup_max_batches) << frames.size() << " frames";
    for (const double ns : frames) EXPECT_GT(ns, 0);
}

TEST(WarmUp, StopsAtItsFrameCap) {
    const SmallCase small;
    SamplingSettings settings = generous_caps();
    settings.warmup_max_batches = 1;
    EXPECT_EQ(warm_up(small.renderer, settings).size(), 1u) << "one frame is never warmed up: only the cap stops it";
    settings.warmup_max_batches = 0;
    EXPECT_TRUE(warm_up(small.renderer, settings).empty());
}

// With no time to spend, by its own cap or by a visit with no timeout, it
// draws nothing: the time is checked before each frame.
TEST(WarmUp, StopsAtItsTimeCapAndAtAQuarterOfTheVisit) {
    const SmallCase small;
    SamplingSettings settings = generous_caps();
    settings.warmup_max_s = 0;
    EXPECT_TRUE(warm_up(small.renderer, settings).empty());
    settings = generous_caps();
    settings.stopping.timeout_s = 0;
    EXPECT_TRUE(warm_up(small.renderer, settings).empty());
}
