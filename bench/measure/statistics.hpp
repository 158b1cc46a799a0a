#pragma once
// Robust statistics for timing samples. Frame timings are skewed and
// heavy-tailed (preemption, clock changes), so everything here is built on
// medians and ranks rather than on means and normality. Every function throws
// InputError on an empty or non-finite sample set, except the _of_sorted forms,
// whose callers keep checked samples and which only assert.
#include <cstddef>
#include <span>
#include <vector>

namespace litbench {

struct Summary {
    double median = 0, mean = 0, min = 0, max = 0;
    double stddev = 0;  // sample standard deviation (n - 1); 0 for one sample
    std::size_t count = 0;
};
Summary summarize(std::span<const double> samples);

double median(std::span<const double> samples);
// The same for a caller that keeps its samples sorted (the stopping rule), so
// that adding one sample does not cost a sort.
double median_of_sorted(std::span<const double> sorted);

struct Interval {
    double low = 0, high = 0;
};

// Distribution-free confidence interval of the median: [x(k), x(n-k+1)]
// (1-based order statistics) with the largest k whose coverage, from the
// Binomial(n, 1/2) count of samples below the median, is at least
// `confidence`. The binomial is summed exactly up to n = 60; above that k
// comes from the continuity-corrected normal approximation, which picks the
// exact k almost always and is never narrower. Below
// median_ci_min_samples(confidence) samples (6 at 95%) even [x(1), x(n)]
// covers less than asked; then {min, max} is returned anyway, and its true
// coverage is only 1 - 2^(1-n).
Interval median_confidence_interval(std::span<const double> samples, double confidence = 0.95);
Interval median_confidence_interval_of_sorted(std::span<const double> sorted, double confidence = 0.95);
// The smallest n for which an order-statistic interval reaches `confidence`.
std::size_t median_ci_min_samples(double confidence = 0.95);

// (high - low) / 2 / |median|; infinite when the median is 0, because no
// relative precision can be claimed then.
double relative_half_width(const Interval& ci, double median);

// Indices of samples with |x - median| > k * 1.4826 * MAD (1.4826 scales the
// MAD to a standard deviation for normal data). When more than half of the
// samples are equal the MAD is 0 and every sample that differs is reported:
// against a spread of zero, any difference is unusual.
std::vector<std::size_t> mad_outliers(std::span<const double> samples, double k = 3.0);

// Median of the second half over median of the first half, minus 1: 0.03 means
// the second half ran 3% slower (thermal throttling, a background job). With
// an odd count the middle sample belongs to neither half. Needs two samples.
double drift(std::span<const double> samples_in_order);

// Ratio of the medians of two independent sample sets, a / b, with a
// percentile bootstrap interval: each set is resampled on its own, 2000 times,
// from a fixed seed, so that the same inputs always give the same interval.
// Bootstrap rather than Fieller or a log-normal model because timing
// distributions are often multimodal, where those models are wrong. The median
// of b must not be 0.
struct Ratio {
    double value = 0;
    Interval ci;
};
Ratio median_ratio(std::span<const double> a, std::span<const double> b, double confidence = 0.95);

// Two-sided Mann-Whitney U test, normal approximation with tie and continuity
// corrections; matches scipy.stats.mannwhitneyu(a, b, method="asymptotic",
// use_continuity=True): u is U of a (the number of pairs with a > b, ties
// counting one half). When every sample is tied p is 1, as in scipy.
struct RankTest {
    double u = 0;
    double p_value = 1;
};
RankTest mann_whitney_u(std::span<const double> a, std::span<const double> b);

}  // namespace litbench
