#include <functional>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "measure/statistics.hpp"
#include "measure/stopping_rule.hpp"

using namespace litbench;

namespace {

// Synthetic streams of batch times in ns; time is passed in, never measured.
using Stream = std::function<double()>;

Stream tight_stream(unsigned seed) {
    return [random = std::mt19937(seed), jitter = std::normal_distribution<double>(1.0, 0.01)]() mutable {
        return 1e6 * jitter(random);
    };
}

// Stable but heavy-tailed: the median interval keeps shrinking like 1/sqrt(n).
Stream lognormal_stream(unsigned seed) {
    return [random = std::mt19937(seed), spread = std::lognormal_distribution<double>(0.0, 0.5)]() mutable {
        return 1e6 * spread(random);
    };
}

// Two clock states taking turns, with rare Pareto-tailed stalls: the median
// sits in the gap between the states, and no number of samples narrows it.
Stream bimodal_stream(unsigned seed) {
    return [random = std::mt19937(seed), jitter = std::normal_distribution<double>(1.0, 0.01),
            uniform = std::uniform_real_distribution<double>(0.0, 1.0), turn = 0]() mutable {
        const double state = (turn++ % 2 == 0) ? 1e6 : 1.6e6;
        const double stall = uniform(random) < 0.03 ? std::pow(1.0 - uniform(random), -1.0 / 1.5) : 1.0;
        return state * jitter(random) * stall;
    };
}

struct Outcome {
    StopDecision decision;
    std::size_t samples = 0;
    double elapsed_s = 0;
};

Outcome feed(StoppingRule& rule, Stream next, double step_s, std::size_t limit = 100000) {
    Outcome result;
    while (result.samples < limit) {
        ++result.samples;
        result.elapsed_s = step_s * static_cast<double>(result.samples);
        result.decision = rule.add(next(), result.elapsed_s);
        if (result.decision.reason != StopReason::none) {
            break;
        }
    }
    return result;
}

}  // namespace

TEST(StoppingRule, TightStreamConvergesSoonAfterMinSamples) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        StoppingRule rule({});
        const Outcome r = feed(rule, tight_stream(seed), 1e-3);
        EXPECT_EQ(r.decision.reason, StopReason::converged) << "seed " << seed;
        EXPECT_GE(r.samples, 10u);
        EXPECT_LE(r.samples, 30u) << "seed " << seed;
        EXPECT_LE(r.decision.noise, 0.01);
    }
}

TEST(StoppingRule, NoisyBimodalStreamSettlesBeforeTimeout) {
    for (unsigned seed = 1; seed <= 5; ++seed) {
        StoppingRule rule({});
        const Outcome r = feed(rule, bimodal_stream(seed), 1e-4);
        EXPECT_EQ(r.decision.reason, StopReason::settled) << "seed " << seed;
        EXPECT_GE(r.samples, 40u);
        EXPECT_LT(r.elapsed_s, 5.0);
        EXPECT_GT(r.decision.noise, 0.1) << "the median interval spans both states";
    }
}

TEST(StoppingRule, NoisyStreamTimesOutWhenSamplesAreSlow) {
    StoppingRule rule({});
    const Outcome r = feed(rule, bimodal_stream(1), 1.0);
    EXPECT_EQ(r.decision.reason, StopReason::timed_out);
    EXPECT_EQ(r.samples, 5u);
}

// About 2% of stable streams settle early by chance (stopping_rule.hpp); these
// seeds are not among them with libstdc++'s distributions.
TEST(StoppingRule, StableHeavyTailedStreamKeepsImprovingInsteadOfSettling) {
    for (unsigned seed = 1; seed <= 3; ++seed) {
        StoppingRule rule({});
        const Outcome r = feed(rule, lognormal_stream(seed), 1e-3);
        EXPECT_EQ(r.decision.reason, StopReason::timed_out) << "seed " << seed;
        EXPECT_EQ(r.samples, 5000u);
        const auto& history = rule.noise_history();
        EXPECT_LT(history.back().second, history[999].second * 0.6) << "sqrt(1000 / 5000) = 0.45 expected";
    }
}

TEST(StoppingRule, NeverStopsBeforeMinSamplesUnlessTimedOut) {
    StoppingRule rule({.min_samples = 50});
    const Outcome constant = feed(rule, [] { return 1e6; }, 1e-3);
    EXPECT_EQ(constant.decision.reason, StopReason::converged);
    EXPECT_EQ(constant.samples, 50u);
    EXPECT_EQ(constant.decision.noise, 0.0);

    for (unsigned seed = 1; seed <= 3; ++seed) {
        StoppingRule noisy({.min_samples = 30});
        const Outcome r = feed(noisy, bimodal_stream(seed), 1e-4);
        EXPECT_GE(r.samples, 120u) << "settling needs four times min_samples";
    }
}

TEST(StoppingRule, DecisionNoiseIsTheRelativeWidthOfTheMedianInterval) {
    StoppingRule rule({.max_noise = 1e-9});
    Stream next = lognormal_stream(11);
    std::vector<double> fed;
    for (int i = 1; i <= 80; ++i) {
        fed.push_back(next());
        const StopDecision decision = rule.add(fed.back(), 0.01 * i);
        EXPECT_EQ(decision.noise, relative_half_width(median_confidence_interval(fed), median(fed))) << i;
        ASSERT_EQ(rule.noise_history().size(), fed.size());
        EXPECT_EQ(rule.noise_history().back().first, 0.01 * i);
        EXPECT_EQ(rule.noise_history().back().second, decision.noise);
    }
    EXPECT_EQ(rule.samples(), fed);
}

TEST(StoppingRule, SettingsThatCannotGiveAnIntervalAreInputErrors) {
    EXPECT_THROW(StoppingRule({.min_samples = 5}), InputError);
    EXPECT_THROW(StoppingRule({.max_noise = 0.0}), InputError);
    EXPECT_THROW(StoppingRule({.timeout_s = 0.0}), InputError);
    EXPECT_NO_THROW(StoppingRule({.min_samples = 6}));
}
