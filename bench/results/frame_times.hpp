#pragma once
// The tail of a case's time per frame: p50, p90 and p99 of its samples, each
// with a distribution-free 95% interval (docs/statistics.md, "Percentiles of
// sample times").
//
// What a "p99 frame" is here: samples_ns holds one value per sample, and a
// sample is the mean time per frame of a batch of frames_per_sample frames
// (per draw where draws_per_frame > 1). These are percentiles of sample
// times, not of single frames: one long frame in a batch of k shows as 1/k
// of its excess. With frames_per_sample = 1 they are frame-time percentiles;
// above it they understate single-frame tails, never overstate them.
//
// Visits are pooled: the samples of every visit, spread over the run, make
// one distribution, the one a user of the variant meets over that run, with
// its visit-to-visit shifts (memory placement, the machine's state) in its
// spread. The intervals assume independent samples; samples within a visit
// share its conditions, so where visits disagree the intervals are narrower
// than the run-to-run spread of a percentile (the median's estimate, which
// treats the visit as the unit, is clustered_median in statistics.hpp).
#include <array>
#include <cstddef>
#include <optional>
#include <span>
#include <string>

#include <nlohmann/json.hpp>

#include "measure/statistics.hpp"
#include "results/case_result.hpp"

namespace litbench {

// Hyndman and Fan's type 7 (R's default, numpy's "linear"): with h = (n - 1) p,
// x[floor(h)] + (h - floor(h)) (x[floor(h) + 1] - x[floor(h)]), 0-based.
// `sorted` non-empty and ascending, 0 <= p <= 1.
double quantile_of_sorted(std::span<const double> sorted, double p);

// The equal-tailed order-statistic interval [x(l), x(u)] (1-based) of the
// p-quantile: with B ~ Binomial(n, p) the count of samples below it, l the
// largest rank with P(B < l) <= (1 - confidence) / 2 and u the smallest with
// P(B >= u) <= (1 - confidence) / 2, so it covers at least `confidence` for
// any continuous distribution. None where l or u falls outside 1..n: at 95%,
// p50 needs 6 samples, p90 36 and p99 368.
std::optional<Interval> quantile_confidence_interval_of_sorted(std::span<const double> sorted, double p,
                                                               double confidence = 0.95);

struct Percentile {
    double level = 0;  // 0.5, 0.9, 0.99
    double value_ns = 0;
    std::optional<Interval> ci_ns;
};

inline constexpr std::array<double, 3> percentile_levels = {0.50, 0.90, 0.99};

struct SampleTimePercentiles {
    std::array<Percentile, percentile_levels.size()> percentiles;
    std::size_t samples = 0;
};

// None for a case without samples. InputError naming the case on a sample
// that is not finite.
std::optional<SampleTimePercentiles> sample_time_percentiles(const CaseResult& c);

// {"p50_ns", "p50_low_ns", "p50_high_ns", ... "p99_high_ns"}, the bounds
// absent where there is no interval.
nlohmann::json to_json(const SampleTimePercentiles& percentiles);
// "1.23 / 1.4 / 1.9": p50 / p90 / p99 in ms, for the group tables.
std::string percentiles_ms_text(const SampleTimePercentiles& percentiles);

}  // namespace litbench
