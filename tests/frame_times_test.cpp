#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "measure/statistics.hpp"
#include "results/frame_times.hpp"

using namespace litbench;

namespace {

// 1..n ascending, so that the order statistic x(k) is k.
std::vector<double> ranks(int n) {
    std::vector<double> values(static_cast<std::size_t>(n));
    std::iota(values.begin(), values.end(), 1.0);
    return values;
}

CaseResult case_with(std::vector<double> samples) {
    CaseResult c;
    c.id = "family/variant@scene";
    c.samples_ns = std::move(samples);
    return c;
}

// Sample times of a steady case with rare long frames: lognormal around
// 10 ms (sigma 5%), and 3% of samples 1.6 times as long (a preempted
// thread). Its p90 sits in the body, its p99 among the long ones.
struct LongTailed {
    double median_ns = 1e7, sigma = 0.05, long_share = 0.03, long_factor = 1.6;

    double draw(std::mt19937_64& rng) const {
        std::normal_distribution<double> noise(0.0, sigma);
        std::bernoulli_distribution is_long(long_share);
        return median_ns * std::exp(noise(rng)) * (is_long(rng) ? long_factor : 1.0);
    }
    double cdf(double x) const {
        const auto lognormal = [&](double m) { return 0.5 * std::erfc(-std::log(x / m) / sigma / std::sqrt(2.0)); };
        return (1.0 - long_share) * lognormal(median_ns) + long_share * lognormal(median_ns * long_factor);
    }
    // By bisection on the mixture's distribution function.
    double quantile(double p) const {
        double low = median_ns / 4, high = median_ns * 8;
        for (int i = 0; i < 200; ++i) {
            const double mid = (low + high) / 2;
            (cdf(mid) < p ? low : high) = mid;
        }
        return (low + high) / 2;
    }
};

// How often the interval of `level` from `samples` samples covers the true
// quantile, over `sets` simulated sample sets.
double simulated_coverage(const LongTailed& truth, double level, int samples, int sets) {
    std::mt19937_64 rng(31);
    const double true_quantile = truth.quantile(level);
    int covered = 0;
    for (int s = 0; s < sets; ++s) {
        std::vector<double> x(static_cast<std::size_t>(samples));
        for (double& v : x) v = truth.draw(rng);
        std::ranges::sort(x);
        const std::optional<Interval> ci = quantile_confidence_interval_of_sorted(x, level);
        EXPECT_TRUE(ci.has_value()) << samples << " samples";
        if (ci && ci->low <= true_quantile && true_quantile <= ci->high) ++covered;
    }
    return static_cast<double>(covered) / sets;
}

}  // namespace

// By hand from type 7: h = (n - 1) p; x[floor h] + frac(h) (x[floor h + 1] - x[floor h]).
// {10, 20, 30, 40}: p50 h = 1.5 -> 25; p90 h = 2.7 -> 37; p99 h = 2.97 -> 39.7
// (numpy 1.24.2's percentile gives the same).
TEST(FrameTimes, QuantilesFollowHyndmanFanType7) {
    const std::vector<double> four = {10, 20, 30, 40};
    EXPECT_DOUBLE_EQ(quantile_of_sorted(four, 0.50), 25.0);
    EXPECT_DOUBLE_EQ(quantile_of_sorted(four, 0.90), 37.0);
    EXPECT_DOUBLE_EQ(quantile_of_sorted(four, 0.99), 39.7);
    EXPECT_EQ(quantile_of_sorted(four, 0.0), 10.0);
    EXPECT_EQ(quantile_of_sorted(four, 1.0), 40.0);
    // {1..5}: p90 h = 3.6 -> 4.6; p99 h = 3.96 -> 4.96.
    EXPECT_DOUBLE_EQ(quantile_of_sorted(ranks(5), 0.90), 4.6);
    EXPECT_DOUBLE_EQ(quantile_of_sorted(ranks(5), 0.99), 4.96);
    EXPECT_EQ(quantile_of_sorted(std::vector<double>{7}, 0.99), 7.0);
}

TEST(FrameTimes, ACaseIsSortedBeforeItsPercentilesAndPoolsItsVisits) {
    // Two visits, the second slower: the percentiles are of all six samples.
    CaseResult c = case_with({40, 10, 30, 60, 20, 50});
    c.sample_visits = {0, 0, 0, 1, 1, 1};
    const std::optional<SampleTimePercentiles> p = sample_time_percentiles(c);
    ASSERT_TRUE(p.has_value());
    EXPECT_EQ(p->samples, 6u);
    EXPECT_DOUBLE_EQ(p->percentiles[0].value_ns, 35.0);  // h = 2.5 between 30 and 40
    EXPECT_DOUBLE_EQ(p->percentiles[1].value_ns, 55.0);  // h = 4.5 between 50 and 60
    EXPECT_DOUBLE_EQ(p->percentiles[2].value_ns, 59.5);  // h = 4.95
}

// Binomial(36, 0.9): P(B <= 28) = 0.0235 <= 0.025 < P(B <= 29), and
// P(B <= 35) = 1 - 0.9^36 = 0.9775 >= 0.975: [x(29), x(36)]. At 35 samples
// P(B <= 34) = 1 - 0.9^35 = 0.97497 < 0.975: no upper rank. Likewise p99
// needs 1 - 0.99^n >= 0.975, n >= 368, and p50 1 - 0.5^n >= 0.975, n >= 6.
TEST(FrameTimes, TooFewSamplesGiveNoInterval) {
    EXPECT_FALSE(quantile_confidence_interval_of_sorted(ranks(35), 0.90).has_value());
    const std::optional<Interval> p90 = quantile_confidence_interval_of_sorted(ranks(36), 0.90);
    ASSERT_TRUE(p90.has_value());
    EXPECT_EQ(p90->low, 29.0);
    EXPECT_EQ(p90->high, 36.0);
    EXPECT_FALSE(quantile_confidence_interval_of_sorted(ranks(367), 0.99).has_value());
    EXPECT_TRUE(quantile_confidence_interval_of_sorted(ranks(368), 0.99).has_value());
    EXPECT_FALSE(quantile_confidence_interval_of_sorted(ranks(5), 0.50).has_value());
    EXPECT_TRUE(quantile_confidence_interval_of_sorted(ranks(6), 0.50).has_value());
}

// scipy 1.10.1's binom.cdf gives the ranks: Binomial(100, 0.9) -> [x(84), x(96)],
// Binomial(1000, 0.99) -> [x(983), x(997)].
TEST(FrameTimes, IntervalRanksComeFromTheBinomial) {
    const std::optional<Interval> p90 = quantile_confidence_interval_of_sorted(ranks(100), 0.90);
    ASSERT_TRUE(p90.has_value());
    EXPECT_EQ(p90->low, 84.0);
    EXPECT_EQ(p90->high, 96.0);
    const std::optional<Interval> p99 = quantile_confidence_interval_of_sorted(ranks(1000), 0.99);
    ASSERT_TRUE(p99.has_value());
    EXPECT_EQ(p99->low, 983.0);
    EXPECT_EQ(p99->high, 997.0);
}

// At p = 1/2 the equal-tailed interval is the median's (statistics.hpp).
TEST(FrameTimes, TheMedianIntervalIsTheMedianConfidenceInterval) {
    for (const int n : {6, 20, 41, 60}) {
        const std::optional<Interval> p50 = quantile_confidence_interval_of_sorted(ranks(n), 0.50);
        const Interval median = median_confidence_interval(ranks(n));
        ASSERT_TRUE(p50.has_value()) << n;
        EXPECT_EQ(p50->low, median.low) << n;
        EXPECT_EQ(p50->high, median.high) << n;
    }
}

// 2000 simulated sample sets from LongTailed. The interval promises at least
// 95%; with 2000 sets the simulated coverage of a 95% interval falls below
// 0.935 (3 standard errors) by chance once in about 700 runs. At 0.99 or
// above it would be [min, max] (which covers over 0.999 at these counts),
// not the order statistics the binomial picks. scipy 1.10.1's binom gives
// the exact coverage of the chosen ranks: 0.966 at p90 of 300 samples, 0.976
// at p99 of 1000; a 90% interval's would be 0.916 and 0.923.
TEST(FrameTimes, PercentileIntervalsCoverTheTruePercentileOfALongTailedDistribution) {
    const LongTailed truth;
    const double p90 = simulated_coverage(truth, 0.90, 300, 2000);
    EXPECT_GE(p90, 0.935);
    EXPECT_LT(p90, 0.99);
    const double p99 = simulated_coverage(truth, 0.99, 1000, 2000);
    EXPECT_GE(p99, 0.935);
    EXPECT_LT(p99, 0.99);
}

TEST(FrameTimes, JsonHasEachPercentileWithItsBoundsWhereItHasThem) {
    const nlohmann::json few = to_json(*sample_time_percentiles(case_with(ranks(40))));
    EXPECT_DOUBLE_EQ(few.at("p50_ns").get<double>(), 20.5);
    EXPECT_TRUE(few.at("p50_low_ns").is_number());
    EXPECT_TRUE(few.at("p90_high_ns").is_number());
    EXPECT_TRUE(few.at("p99_ns").is_number());
    EXPECT_FALSE(few.contains("p99_low_ns"));
    EXPECT_FALSE(few.contains("p99_high_ns"));
    EXPECT_FALSE(sample_time_percentiles(case_with({})).has_value());
}

TEST(FrameTimes, ANonFiniteSampleIsAnInputErrorNamingTheCase) {
    try {
        sample_time_percentiles(case_with({1.0, std::nan(""), 2.0}));
        FAIL() << "no error";
    } catch (const InputError& error) {
        EXPECT_NE(std::string(error.what()).find("family/variant@scene"), std::string::npos) << error.what();
        EXPECT_NE(std::string(error.what()).find("samples_ns"), std::string::npos) << error.what();
    }
}
