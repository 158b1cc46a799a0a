// The paired-round design, tested by simulation: a clock that drifts while a
// group is sampled, batches timed in the sampler's order (a shuffled round,
// then the same round reversed), and the true ratio known. No GL, no time
// measured: every batch time is computed.
#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "measure/group_sampler.hpp"
#include "measure/statistics.hpp"

using namespace litbench;

namespace {

// A machine whose speed drifts linearly by `drift` over `duration` batches,
// with log-normal batch noise: the batch of a member costing `cost` taken as
// batch number t lasts cost * (1 + drift * t / duration) * noise.
class DriftingClock {
public:
    DriftingClock(unsigned seed, double drift, double duration, double sigma)
        : random_(seed), noise_(0.0, sigma), drift_(drift), duration_(duration) {}
    double batch(double cost) { return cost * (1.0 + drift_ * static_cast<double>(t_++) / duration_) * noise_(random_); }
    std::mt19937& random() { return random_; }

private:
    std::mt19937 random_;
    std::lognormal_distribution<double> noise_;
    double drift_, duration_;
    std::size_t t_ = 0;
};

// `blocks` blocks of paired rounds over members with `costs`, as the sampler
// orders them, all in visit `visit`.
void sample_blocks(DriftingClock& clock, const std::vector<double>& costs, std::size_t blocks, int visit,
                   std::vector<MemberSamples>& members) {
    members.resize(costs.size());
    std::vector<std::size_t> order(costs.size());
    std::iota(order.begin(), order.end(), 0);
    const auto take = [&](std::size_t i) {
        members[i].ns_per_frame.push_back(clock.batch(costs[i]));
        members[i].visit_of.push_back(visit);
    };
    for (std::size_t b = 0; b < blocks; ++b) {
        std::shuffle(order.begin(), order.end(), clock.random());
        for (std::size_t i : order) take(i);
        for (auto i = order.rbegin(); i != order.rend(); ++i) take(*i);
    }
}

bool covers(const Interval& ci, double truth) { return ci.low <= truth && truth <= ci.high; }

constexpr int simulated_runs = 1000;
constexpr double true_ratio = 1.05;
constexpr double drift_over_run = 0.10;
constexpr double batch_sigma = 0.05;

}  // namespace

TEST(PairedRatio, CoversTheTrueRatioUnderA10PercentDrift) {
    int covered = 0;
    for (int run = 0; run < simulated_runs; ++run) {
        const std::size_t blocks = 20;
        DriftingClock clock(1000 + run, drift_over_run, 2.0 * 2 * blocks, batch_sigma);
        std::vector<MemberSamples> members;
        sample_blocks(clock, {1e6, true_ratio * 1e6}, blocks, 0, members);
        const BlockRatios ratios = block_ratios(members[1], members[0]);
        ASSERT_EQ(ratios.ratios.size(), blocks);
        covered += covers(clustered_median(split_by_cluster(ratios.ratios, ratios.visit_of)).ci, true_ratio);
    }
    EXPECT_GE(covered, 0.93 * simulated_runs) << covered << " of " << simulated_runs;
}

// The old design under the same drift: members sampled interleaved until each
// stopped on its own, so one stopped after 10 batches and the other went on
// alone to 88, its tail measured on a slower machine; the ratio came from two
// independently resampled sets. Its interval misses the truth far too often.
TEST(PairedRatio, TheUnpairedMethodFailsTheSameTest) {
    constexpr int runs = simulated_runs;
    int covered = 0;
    for (int run = 0; run < runs; ++run) {
        DriftingClock clock(1000 + run, drift_over_run, 10 * 2 + 78, batch_sigma);
        std::vector<double> baseline, member;
        for (int i = 0; i < 88; ++i) {
            if (i < 10) baseline.push_back(clock.batch(1e6));
            member.push_back(clock.batch(true_ratio * 1e6));
        }
        covered += covers(clustered_median_ratio({member}, {baseline}).ci, true_ratio);
    }
    EXPECT_LT(covered, 0.80 * runs) << covered << " of " << runs;
}

// Identical code under drift: the paired interval calls it different about as
// often as its confidence allows, and no more.
TEST(PairedRatio, IdenticalMembersAreCalledDifferentAtTheNominalRate) {
    int different = 0;
    for (int run = 0; run < simulated_runs; ++run) {
        DriftingClock clock(5000 + run, drift_over_run, 3.0 * 2 * 15, 0.2);
        std::vector<MemberSamples> members;
        sample_blocks(clock, {1e6, 1e6, 2e6}, 15, 0, members);
        const BlockRatios ratios = block_ratios(members[1], members[0]);
        different += !covers(clustered_median(split_by_cluster(ratios.ratios, ratios.visit_of)).ci, 1.0);
    }
    EXPECT_LE(different, 0.07 * simulated_runs) << different << " of " << simulated_runs;
}

// Visits that disagree (a layout bias drawn afresh per visit) widen the
// clustered interval beyond the one that pools the blocks as if independent.
TEST(PairedRatio, DisagreeingVisitsWidenTheInterval) {
    DriftingClock clock(7, 0.0, 1.0, 0.01);
    std::vector<MemberSamples> members;
    const double biases[] = {0.97, 1.03, 1.00};
    for (int v = 0; v < 3; ++v) sample_blocks(clock, {1e6, biases[v] * 1e6}, 12, v, members);
    const BlockRatios ratios = block_ratios(members[1], members[0]);
    ASSERT_EQ(ratios.ratios.size(), 36u);
    const Interval pooled = median_confidence_interval(ratios.ratios);
    const Interval clustered = clustered_median(split_by_cluster(ratios.ratios, ratios.visit_of)).ci;
    EXPECT_GT(clustered.high - clustered.low, 1.5 * (pooled.high - pooled.low));
    EXPECT_LE(clustered.low, 0.985);
    EXPECT_GE(clustered.high, 1.015);
}

TEST(PairedRatio, BlocksNeverSpanTwoVisits) {
    MemberSamples a, b;
    a.ns_per_frame = {1, 1, 1, 2, 2}, a.visit_of = {0, 0, 0, 1, 1};
    b.ns_per_frame = {1, 1, 1, 1, 1}, b.visit_of = a.visit_of;
    const BlockRatios r = block_ratios(a, b);
    ASSERT_EQ(r.ratios.size(), 2u);  // rounds 0-1, then the odd round 2 is left out, then 3-4
    EXPECT_DOUBLE_EQ(r.ratios[0], 1.0);
    EXPECT_DOUBLE_EQ(r.ratios[1], 2.0);
    EXPECT_EQ(r.visit_of, (std::vector<int>{0, 1}));
}

TEST(PairedRatio, EachVisitGetsItsShareOfTheBudget) {
    SamplingSettings s;
    s.stopping = {.max_noise = 0.02, .min_samples = 10, .timeout_s = 1.2};
    s.visits = 4;
    const StoppingSettings v = visit_stopping(s);
    EXPECT_DOUBLE_EQ(v.max_noise, 0.04);
    EXPECT_DOUBLE_EQ(v.timeout_s, 0.3);
    EXPECT_EQ(v.min_samples, median_ci_min_samples());  // 10 / 4 rounds up to 3, below what an interval needs
    s.visits = 1;
    EXPECT_EQ(visit_stopping(s).min_samples, 10u);
}

TEST(ClusteredStatistics, MalformedClustersAreInputErrors) {
    const std::vector<double> values{1, 2, 3};
    EXPECT_THROW(split_by_cluster(values, std::vector<int>{0, 1}), InputError);
    EXPECT_THROW(split_by_cluster(values, std::vector<int>{0, -1, 0}), InputError);
    EXPECT_THROW(clustered_median(Clusters{}), InputError);
    EXPECT_THROW(clustered_median_ratio(Clusters{{1, 2}}, Clusters{{0, 0}}), InputError);
    EXPECT_EQ(split_by_cluster(values, std::vector<int>{2, 0, 2}).size(), 2u);  // the empty cluster 1 is dropped
}

// One batch size for the whole group, a power of two nearest the target.
TEST(PairedRatio, BatchesArePowersOfTwoNearestTheTarget) {
    EXPECT_EQ(frames_per_batch(10e6, 9.6e6), 1);
    EXPECT_EQ(frames_per_batch(10e6, 5e6), 2);
    EXPECT_EQ(frames_per_batch(10e6, 2.4e6), 4);
    EXPECT_EQ(frames_per_batch(10e6, 300e6), 1);
    for (double frame = 0.1e6; frame < 20e6; frame *= 1.1) {
        const int n = frames_per_batch(10e6, frame);
        EXPECT_EQ(n & (n - 1), 0) << n;
        EXPECT_LE(n * frame, 10e6 * std::sqrt(2.0) * 1.0001 + (n == 1 ? frame : 0));
    }
}

// One visit of three values has no interval; three visits of one value each
// have one, with 2 degrees of freedom: the visits' spread is what it needs.
TEST(ClusteredStatistics, TooFewValuesGiveNoInterval) {
    const Estimate one = clustered_median(Clusters{{1.1, 1.2, 1.3}});
    EXPECT_DOUBLE_EQ(one.value, 1.2);
    EXPECT_EQ(one.ci.low, 0.0);
    EXPECT_TRUE(std::isinf(one.ci.high));
    EXPECT_TRUE(std::isinf(one.log_se));
    const Estimate three = clustered_median(Clusters{{1.1}, {1.2}, {1.3}});
    EXPECT_NEAR(three.value, std::cbrt(1.1 * 1.2 * 1.3), 1e-12);
    EXPECT_EQ(three.df, 2.0);
    EXPECT_GT(three.ci.low, 0.9);
    EXPECT_LT(three.ci.high, 1.6);
}

// Seen in an A/A run: one visit of an identical copy came out 22% fast for
// all its 27 blocks (the others held 12 and 6 blocks near 1). Every visit
// weighs the same, so that visit does not outvote the two others, and the
// interval is as wide as their disagreement: it covers 1.
TEST(ClusteredMedian, AVisitWithManySamplesWeighsAsMuchAsAnyOther) {
    const Clusters visits = {std::vector<double>(27, 0.78), {0.99, 1.0, 1.01, 1.0, 0.98, 1.02, 1.0, 1.0, 0.99, 1.01, 1.0, 1.0},
                             {1.0, 0.99, 1.01, 1.0, 1.0, 1.0}};
    EXPECT_NEAR(clustered_center(visits), std::cbrt(0.78), 1e-12) << "the geometric mean of the visits' medians";
    EXPECT_NEAR(median(pooled(visits)), 0.78, 1e-12) << "the pooled median the estimate is not";
    const Estimate e = clustered_median(visits);
    EXPECT_EQ(e.value, clustered_center(visits));
    EXPECT_LT(e.ci.low, 0.78);
    EXPECT_GT(e.ci.high, 1.0);
    EXPECT_EQ(clustered_center({{1, 2, 3}}), 2.0) << "one cluster: its median";
}

// Issue 29: a baseline's batch the clock read as 0 ns made the block ratios
// over it infinite, and the run stopped on "sorted samples: a sample is not a
// finite number", an input error (exit 2) that named nothing.
// The sampler's check makes it a timer failure that names the case, the
// clock and the batch, and says what to try.
TEST(PairedRatio, ABatchReadAsZeroOrLessIsATimerFailureNotAnInfiniteRatio) {
    SamplingSettings settings;
    settings.sample_target_s = 0.002;
    EXPECT_EQ(checked_batch_ns(1.5e6, TimerMode::plain, "f/v@s", 4, settings), 1.5e6);
    for (const double read_ns : {0.0, -1.0}) {
        try {
            checked_batch_ns(read_ns, TimerMode::flush, "f/v@s/lights=8", 4, settings);
            ADD_FAILURE() << read_ns << " ns taken as a sample";
        } catch (const DeviceError& e) {
            const std::string message = e.what();
            EXPECT_NE(message.find("timer failure on f/v@s/lights=8: the gl-timer+flush clock read"), std::string::npos) << message;
            EXPECT_NE(message.find("batch was 4 frames, sized to --sample-ms 2"), std::string::npos) << message;
            EXPECT_NE(message.find("(--sample-ms 20)"), std::string::npos) << message;
        }
    }
}

// An interruption in one batch of a pair leaves the block's ratio alone.
TEST(PairedRatio, AnInterruptedBatchDoesNotMoveItsBlock) {
    EXPECT_DOUBLE_EQ(block_ratio(1.0, 1.6, 1.0, 1.0), 1.0);
    EXPECT_DOUBLE_EQ(block_ratio(1.05, 1.05, 1.6, 1.0), 1.05);
    EXPECT_DOUBLE_EQ(block_ratio(1.6, 1.6, 1.0, 1.0), 1.6) << "both batches interrupted: the block says so";
}

// A machine that interrupts a fifth of the batches, each by half again (what
// the 2-core build machine does to 7-9 ms frames): identical code's block
// ratios spread less than half as much as with the sum of each pair's
// batches, and the paired interval still covers 1 at its nominal rate.
TEST(PairedRatio, InterruptionsSpreadTheBlocksOfIdenticalCodeLessThanTheSumsDid) {
    std::mt19937 random(3);
    std::bernoulli_distribution interrupted(0.2);
    std::lognormal_distribution<double> jitter(0.0, 0.01);
    const auto batch = [&] { return 8e6 * jitter(random) * (interrupted(random) ? 1.5 : 1.0); };
    const auto spread = [](std::vector<double> ratios) {
        for (double& r : ratios) r = std::log(r);
        const double m = median(ratios);
        for (double& r : ratios) r = std::abs(r - m);
        return median(ratios);
    };
    int different = 0;
    std::vector<double> faster_spreads, sum_spreads;
    for (int run = 0; run < 200; ++run) {
        std::vector<double> faster, sums;
        for (int block = 0; block < 20; ++block) {
            const double a1 = batch(), b1 = batch(), b2 = batch(), a2 = batch();  // ABBA
            faster.push_back(block_ratio(a1, a2, b1, b2));
            sums.push_back((a1 + a2) / (b1 + b2));
        }
        faster_spreads.push_back(spread(faster));
        sum_spreads.push_back(spread(sums));
        different += !covers(clustered_median({faster}).ci, 1.0);
    }
    EXPECT_LT(median(faster_spreads), 0.5 * median(sum_spreads));
    EXPECT_LE(different, 14) << "of 200 runs";
}
