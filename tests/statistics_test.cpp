#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "measure/statistics.hpp"

using namespace litbench;

namespace {

// A steady timing with one preempted sample at the end.
const std::vector<double> planted = {12.1, 11.8, 12.5, 13.0, 11.9, 12.2, 12.8, 12.0, 12.4, 30.0};

// 1..n in a fixed shuffled order, so that x(k) == k.
std::vector<double> ranks_shuffled(int n) {
    std::vector<double> values(static_cast<std::size_t>(n));
    std::iota(values.begin(), values.end(), 1.0);
    std::shuffle(values.begin(), values.end(), std::mt19937(7));
    return values;
}

void expect_order_statistics(int n, double confidence, double low, double high) {
    const Interval ci = median_confidence_interval(ranks_shuffled(n), confidence);
    EXPECT_EQ(ci.low, low) << "n = " << n << ", confidence " << confidence;
    EXPECT_EQ(ci.high, high) << "n = " << n << ", confidence " << confidence;
}

}  // namespace

// Reference values from numpy 1.24.2 (median, mean, std with ddof=1), as used by scipy 1.10.1.
TEST(Statistics, SummaryMatchesNumpy) {
    const Summary s = summarize(planted);
    EXPECT_DOUBLE_EQ(s.median, 12.3);
    EXPECT_DOUBLE_EQ(s.mean, 14.07);
    EXPECT_DOUBLE_EQ(s.stddev, 5.6105159200281118);
    EXPECT_EQ(s.min, 11.8);
    EXPECT_EQ(s.max, 30.0);
    EXPECT_EQ(s.count, 10u);

    const Summary odd = summarize(std::vector<double>{3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5});
    EXPECT_EQ(odd.median, 4.0);
    EXPECT_DOUBLE_EQ(odd.stddev, 2.3664319132398464);

    const Summary one = summarize(std::vector<double>{2.5});
    EXPECT_EQ(one.median, 2.5);
    EXPECT_EQ(one.stddev, 0.0);
}

TEST(Statistics, EmptyOrNonFiniteSamplesAreInputErrors) {
    const std::vector<double> none;
    const std::vector<double> with_nan = {1.0, std::nan(""), 2.0};
    EXPECT_THROW(summarize(none), InputError);
    EXPECT_THROW(summarize(with_nan), InputError);
    EXPECT_THROW(median_confidence_interval(none), InputError);
    EXPECT_THROW(mad_outliers(none), InputError);
    EXPECT_THROW(drift(std::vector<double>{1.0}), InputError);
    EXPECT_THROW(clustered_median_ratio({planted}, {none}), InputError);
    EXPECT_THROW(mann_whitney_u(none, planted), InputError);
    EXPECT_THROW(median_confidence_interval(planted, 1.0), InputError);
    EXPECT_THROW(median_confidence_interval(planted, 0.0), InputError);
    EXPECT_THROW(mad_outliers(planted, 0.0), InputError);
}

// Ranks from scipy 1.10.1: the largest k with binom.cdf(k - 1, n, 0.5) <= (1 - confidence) / 2.
// n <= 60 is summed exactly here; 61, 100 and 1000 use the normal approximation.
TEST(Statistics, MedianIntervalIsTheBinomialOrderStatistics) {
    expect_order_statistics(6, 0.95, 1, 6);
    expect_order_statistics(10, 0.95, 2, 9);
    expect_order_statistics(11, 0.95, 2, 10);
    expect_order_statistics(20, 0.95, 6, 15);
    expect_order_statistics(60, 0.95, 22, 39);
    expect_order_statistics(61, 0.95, 23, 39);
    expect_order_statistics(100, 0.95, 40, 61);
    expect_order_statistics(1000, 0.95, 469, 532);

    expect_order_statistics(10, 0.90, 2, 9);
    expect_order_statistics(20, 0.90, 6, 15);
    expect_order_statistics(100, 0.90, 42, 59);
    expect_order_statistics(1000, 0.90, 474, 527);
    expect_order_statistics(10, 0.99, 1, 10);
    expect_order_statistics(20, 0.99, 4, 17);
    expect_order_statistics(100, 0.99, 37, 64);
    expect_order_statistics(1000, 0.99, 459, 542);
}

TEST(Statistics, TooFewSamplesForAnIntervalGiveMinAndMax) {
    EXPECT_EQ(median_ci_min_samples(0.95), 6u);
    EXPECT_EQ(median_ci_min_samples(0.90), 5u);
    EXPECT_EQ(median_ci_min_samples(0.99), 8u);
    expect_order_statistics(5, 0.95, 1, 5);
    expect_order_statistics(1, 0.95, 1, 1);
}

TEST(Statistics, MedianIntervalOfPlantedSamples) {
    const Interval ci = median_confidence_interval(planted);
    EXPECT_EQ(ci.low, 11.9);
    EXPECT_EQ(ci.high, 13.0);
    EXPECT_DOUBLE_EQ(relative_half_width(ci, 12.3), 1.1 / 2 / 12.3);
    EXPECT_DOUBLE_EQ(relative_half_width({-3.0, -1.0}, -2.0), 0.5);
    EXPECT_TRUE(std::isinf(relative_half_width({-1.0, 1.0}, 0.0)));
}

// At n = 100 the interval [x(40), x(61)] covers the median with probability
// 0.9648; 1000 trials put the observed rate within 0.006 of that (one sd).
TEST(Statistics, MedianIntervalCoversTheTrueMedian) {
    std::mt19937 random(2024);
    std::normal_distribution<double> normal(5.0, 2.0);
    int covered = 0;
    const int trials = 1000;
    for (int trial = 0; trial < trials; ++trial) {
        std::vector<double> samples(100);
        std::generate(samples.begin(), samples.end(), [&] { return normal(random); });
        const Interval ci = median_confidence_interval(samples);
        covered += ci.low <= 5.0 && 5.0 <= ci.high;
    }
    const double rate = static_cast<double>(covered) / trials;
    EXPECT_GT(rate, 0.94);
    EXPECT_LT(rate, 0.985);
}

TEST(Statistics, MadOutliersFindThePlantedSample) {
    // scipy 1.10.1: median_abs_deviation(planted) = 0.35, so the limit is 3 * 1.4826 * 0.35 = 1.557.
    EXPECT_EQ(mad_outliers(planted), std::vector<std::size_t>{9});
    EXPECT_EQ(mad_outliers(planted, 1.0), (std::vector<std::size_t>{3, 9}));  // |13.0 - 12.3| > 0.519
    const std::vector<double> steady = {1.0, 1.1, 0.9, 1.05, 0.95};
    EXPECT_TRUE(mad_outliers(steady).empty());
    // Zero spread: whatever differs is unusual.
    EXPECT_EQ(mad_outliers(std::vector<double>{2, 2, 2, 2, 3}), std::vector<std::size_t>{4});
}

TEST(Statistics, DriftSignFollowsTheSlowdown) {
    const std::vector<double> slowing = {100, 101, 99, 100, 103, 104, 102, 103};
    EXPECT_NEAR(drift(slowing), 0.03, 1e-12);
    const std::vector<double> warming = {110, 111, 109, 555, 100, 101, 99};  // the middle sample is in neither half
    EXPECT_DOUBLE_EQ(drift(warming), 100.0 / 110.0 - 1.0);
    EXPECT_EQ(drift(std::vector<double>{7, 7, 7, 7}), 0.0);
}

// scipy 1.10.1: scipy.stats.mannwhitneyu(a, b, method="asymptotic", use_continuity=True).
TEST(Statistics, MannWhitneyMatchesScipy) {
    const std::vector<double> a = {1.83, 0.50, 1.62, 2.48, 1.68, 1.88, 1.55, 3.06, 1.30};
    const std::vector<double> b = {0.878, 0.647, 0.598, 2.05, 1.06, 1.29, 1.06, 3.14, 1.29};
    const RankTest no_ties = mann_whitney_u(a, b);
    EXPECT_EQ(no_ties.u, 58.0);
    EXPECT_NEAR(no_ties.p_value, 0.13291945818531892, 1e-12);

    const std::vector<double> c = {1, 2, 2, 3, 3, 3, 4, 5};
    const std::vector<double> d = {3, 4, 4, 5, 6, 6, 7};
    const RankTest ties = mann_whitney_u(c, d);
    EXPECT_EQ(ties.u, 7.0);
    EXPECT_NEAR(ties.p_value, 0.015984685125196244, 1e-12);
    const RankTest swapped = mann_whitney_u(d, c);
    EXPECT_EQ(swapped.u, 49.0);
    EXPECT_NEAR(swapped.p_value, 0.015984685125196244, 1e-12);

    const RankTest separated = mann_whitney_u(planted, std::vector<double>{3, 1, 4, 1, 5, 9, 2, 6, 5, 3, 5});
    EXPECT_EQ(separated.u, 110.0);
    EXPECT_NEAR(separated.p_value, 0.00012041853832864131, 1e-14);

    const RankTest all_tied = mann_whitney_u(std::vector<double>{5, 5, 5}, std::vector<double>{5, 5});
    EXPECT_EQ(all_tied.u, 3.0);
    EXPECT_EQ(all_tied.p_value, 1.0);
}

TEST(Statistics, MedianRatioIsDeterministicAndBracketsTheTruth) {
    std::mt19937 random(99);
    std::lognormal_distribution<double> jitter(0.0, 0.05);
    std::vector<double> fast(60), slow(80);
    std::generate(fast.begin(), fast.end(), [&] { return 1000.0 * jitter(random); });
    std::generate(slow.begin(), slow.end(), [&] { return 1500.0 * jitter(random); });

    const Ratio r = clustered_median_ratio({slow}, {fast});
    EXPECT_NEAR(r.value, median(slow) / median(fast), 1e-12);
    EXPECT_LT(r.ci.low, r.value);
    EXPECT_GT(r.ci.high, r.value);
    EXPECT_LT(r.ci.low, 1.5);
    EXPECT_GT(r.ci.high, 1.5);
    EXPECT_GT(r.ci.low, 1.4);  // 5% jitter over 60+ samples pins the ratio far tighter than this
    EXPECT_LT(r.ci.high, 1.6);

    const Ratio narrower = clustered_median_ratio({slow}, {fast}, 0.5);
    EXPECT_GT(narrower.ci.low, r.ci.low);
    EXPECT_LT(narrower.ci.high, r.ci.high);
    EXPECT_NEAR(interval_at(r, 0.5).low, narrower.ci.low, 1e-9);

    const Ratio same = clustered_median_ratio({fast}, {fast});
    EXPECT_EQ(same.value, 1.0);
    EXPECT_LE(same.ci.low, 1.0);
    EXPECT_GE(same.ci.high, 1.0);
}

// One visit each: the ratio of two medians, each with McKean and Schrader's
// standard error. Two sets of 15 skewed values each, 2000 times: the 95%
// interval covers the true ratio of medians at least 93% of the time and at
// most 99% (the order statistics it starts from cover 96.5% at n = 15, not
// 95%, so its standard error is a little too large; 98% was measured).
TEST(Statistics, OneVisitMedianRatioCoversAtItsConfidence) {
    std::mt19937 random(5);
    std::lognormal_distribution<double> skewed(0.0, 0.3);
    int covered = 0;
    for (int trial = 0; trial < 2000; ++trial) {
        std::vector<double> a(15), b(15);
        std::generate(a.begin(), a.end(), [&] { return 1.6 * skewed(random); });
        std::generate(b.begin(), b.end(), [&] { return skewed(random); });
        const Ratio r = clustered_median_ratio({a}, {b});
        covered += r.ci.low <= 1.6 && 1.6 <= r.ci.high;
    }
    EXPECT_GE(covered, 1860);
    EXPECT_LE(covered, 1980);
}

TEST(Statistics, MedianRatioRejectsAZeroDenominator) {
    EXPECT_THROW(clustered_median_ratio({planted}, {{0, 0, 1}}), InputError);
}

// The p-value and the interval are one test: the 95% interval excludes 1
// exactly when p < 0.05.
TEST(ClusteredRatioPValue, AgreesWithTheInterval) {
    std::mt19937 random(11);
    std::normal_distribution<double> noise(0.0, 0.04);
    int disagreements = 0, excluded = 0;
    for (int trial = 0; trial < 200; ++trial) {
        const double shift = 0.0004 * trial;  // 0 to 8%: from clearly one to clearly not
        Clusters a(3), b(3);
        for (int v = 0; v < 3; ++v)
            for (int i = 0; i < 10; ++i) {
                a[v].push_back(std::exp(shift + noise(random)));
                b[v].push_back(std::exp(noise(random)));
            }
        const Ratio r = clustered_median_ratio(a, b);
        const double p = clustered_ratio_p_value(a, b);
        const bool outside = r.ci.low > 1 || r.ci.high < 1;
        excluded += outside;
        disagreements += outside != (p < 0.05);
    }
    EXPECT_EQ(disagreements, 0);
    EXPECT_GT(excluded, 40);
    EXPECT_LT(excluded, 190);
}

// Without resampling, a p-value is resolved however small: what a family
// gate over many cases needs (alpha / m).
TEST(ClusteredRatioPValue, ResolvesSmallValuesWithoutResampling) {
    Clusters a{{1.10, 1.11, 1.12, 1.09, 1.10, 1.11}, {1.12, 1.12, 1.11, 1.13, 1.12, 1.11}, {1.09, 1.10, 1.10, 1.09, 1.11, 1.10}};
    Clusters b{{1.00, 1.01, 0.99, 1.00, 1.01, 1.00}, {1.00, 0.99, 1.01, 1.00, 1.00, 1.01}, {1.01, 1.02, 1.01, 1.00, 1.01, 1.02}};
    const double p = clustered_ratio_p_value(a, b);
    EXPECT_GT(p, 0);
    EXPECT_LT(p, 1e-3);
    EXPECT_DOUBLE_EQ(clustered_ratio_p_value(a, a), 1.0);
}
