// The interval over visits, tested by simulation where visits disagree: each
// visit's block ratios share a log-normal visit effect (tau: code placement,
// buffer layout, the machine's state during it) on top of each block's own
// noise (sigma). The truth is known, so coverage is counted, on both sides:
// an interval must cover the true ratio at its confidence and not be far
// wider than one that knew tau and sigma (the oracle). A two-level bootstrap
// with a sqrt(K / (K - 1)) widening, litbench's method before, covered 77% to
// 90% of the time at K = 3 in the cells with a visit effect.
#include <cmath>
#include <random>
#include <vector>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "measure/statistics.hpp"

using namespace litbench;

namespace {

struct Cell {
    double tau, sigma;
    int blocks;  // a visit
};

// The variance of the median of `blocks` standard normal values, by simulation.
double median_variance(int blocks, std::mt19937_64& random) {
    std::normal_distribution<double> normal;
    double sum = 0, squares = 0;
    constexpr int draws = 20000;
    for (int i = 0; i < draws; ++i) {
        std::vector<double> x(static_cast<std::size_t>(blocks));
        for (double& v : x) v = normal(random);
        const double m = median(x);
        sum += m, squares += m * m;
    }
    return squares / draws - (sum / draws) * (sum / draws);
}

struct Coverage {
    double covered = 0, width_over_oracle = 0;
};

Coverage coverage(const Cell& cell, int visits, int trials, unsigned seed) {
    constexpr double truth = 1.05;
    std::mt19937_64 random(seed);
    std::normal_distribution<double> visit_effect(0.0, cell.tau), block_noise(0.0, cell.sigma);
    const double oracle_se = std::sqrt((cell.tau * cell.tau + cell.sigma * cell.sigma * median_variance(cell.blocks, random)) / visits);
    const double oracle_width = 2 * 1.959963984540054 * oracle_se;  // on the log scale
    int covered = 0;
    double widths = 0;
    for (int trial = 0; trial < trials; ++trial) {
        Clusters clusters(static_cast<std::size_t>(visits));
        for (auto& visit : clusters) {
            const double effect = cell.tau > 0 ? visit_effect(random) : 0.0;
            for (int b = 0; b < cell.blocks; ++b) visit.push_back(truth * std::exp(effect + block_noise(random)));
        }
        const Interval ci = clustered_median(clusters).ci;
        covered += ci.low <= truth && truth <= ci.high;
        widths += std::log(ci.high / ci.low);
    }
    return {static_cast<double>(covered) / trials, widths / trials / oracle_width};
}

// The cells where the bootstrap failed, and one without a visit effect.
const Cell cells[] = {{0.00, 0.03, 8}, {0.02, 0.03, 8}, {0.02, 0.01, 8}, {0.05, 0.01, 8}, {0.02, 0.03, 40}};

// 2000 trials a cell: coverage's standard error is 0.5%, so 93% to 97%
// tells 95% from 90% by six of them.
constexpr int trials = 2000;

void expect_coverage(int visits, double widest) {
    unsigned seed = 1;
    for (const Cell& cell : cells) {
        const Coverage c = coverage(cell, visits, trials, seed++);
        const auto where = ::testing::Message() << "K " << visits << ", tau " << cell.tau << ", sigma " << cell.sigma << ", "
                                                << cell.blocks << " blocks: covered " << c.covered << ", width x"
                                                << c.width_over_oracle << " the oracle's";
        ::testing::Test::RecordProperty(fmt::format("K{}_tau{}_sigma{}_blocks{}", visits, cell.tau, cell.sigma, cell.blocks),
                                        fmt::format("covered {:.4f}, width x{:.3f}", c.covered, c.width_over_oracle));
        EXPECT_GE(c.covered, 0.93) << where;
        EXPECT_LE(c.covered, 0.97) << where;
        EXPECT_LE(c.width_over_oracle, widest) << where;
        EXPECT_GE(c.width_over_oracle, 1.0) << where << ": narrower than knowing the variances allows";
    }
}

}  // namespace

// t(2) s / sqrt(3) is on average 1.95 times the oracle's 1.96 sd / sqrt(3).
TEST(VisitInterval, CoversAtThreeVisitsWhenVisitsDisagree) { expect_coverage(3, 2.1); }

// t(5): 1.25 times the oracle's.
TEST(VisitInterval, CoversAtSixVisitsWhenVisitsDisagree) { expect_coverage(6, 1.35); }

// The equivalence test's 90% interval comes from the same spread.
TEST(VisitInterval, AnIntervalAtAnotherConfidenceComesFromTheSameSpread) {
    Clusters clusters = {{1.01, 1.02, 1.00}, {0.99, 1.00, 0.98}, {1.03, 1.02, 1.04}};
    const Estimate e95 = clustered_median(clusters), e90 = clustered_median(clusters, 0.90);
    EXPECT_NEAR(interval_at(e95, 0.90).low, e90.ci.low, 1e-9);
    EXPECT_NEAR(interval_at(e95, 0.90).high, e90.ci.high, 1e-9);
    EXPECT_GT(e90.ci.low, e95.ci.low);
    EXPECT_EQ(e95.df, 2.0);
}
