#include "measure/statistics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <string>
#include <utility>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

void check_samples(std::span<const double> samples, const char* what) {
    if (samples.empty()) {
        throw InputError(std::string(what) + ": no samples");
    }
    // A NaN would break the strict weak ordering every sort here relies on.
    if (!std::all_of(samples.begin(), samples.end(), [](double x) { return std::isfinite(x); })) {
        throw InputError(std::string(what) + ": a sample is not a finite number");
    }
}

std::vector<double> sorted_copy(std::span<const double> samples, const char* what) {
    check_samples(samples, what);
    std::vector<double> sorted(samples.begin(), samples.end());
    std::sort(sorted.begin(), sorted.end());
    return sorted;
}

// Reorders `values`; a full sort is not needed for the middle.
double median_in_place(std::vector<double>& values) {
    assert(!values.empty());
    const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
    std::nth_element(values.begin(), middle, values.end());
    if (values.size() % 2 == 1) {
        return *middle;
    }
    return (*std::max_element(values.begin(), middle) + *middle) / 2.0;
}

double normal_upper_tail(double z) { return 0.5 * std::erfc(z / std::sqrt(2.0)); }

// Bisection: slow but exact to the last bit, and this runs once per interval.
double normal_quantile(double p) {
    assert(p > 0.0 && p < 1.0);
    double low = -40.0, high = 40.0;
    for (int i = 0; i < 100; ++i) {
        const double mid = (low + high) / 2.0;
        (1.0 - normal_upper_tail(mid) < p ? low : high) = mid;
    }
    return (low + high) / 2.0;
}

constexpr std::size_t exact_binomial_max_n = 60;

// The 1-based lower order statistic k of the median interval, or 0 when even
// k = 1 covers less than `confidence`.
std::size_t median_ci_lower_rank(std::size_t n, double confidence) {
    const double tail = (1.0 - confidence) / 2.0;
    if (n <= exact_binomial_max_n) {
        // P(B <= j) for B ~ Binomial(n, 1/2); the interval [x(k), x(n-k+1)]
        // misses the median with probability 2 P(B <= k-1).
        double pmf = std::ldexp(1.0, -static_cast<int>(n));
        double cdf = pmf;
        std::size_t k = 0;
        while (cdf <= tail) {
            ++k;
            pmf *= static_cast<double>(n - k + 1) / static_cast<double>(k);
            cdf += pmf;
        }
        return k;
    }
    const double z = normal_quantile(1.0 - tail);
    const double k = std::floor((static_cast<double>(n) + 1.0 - z * std::sqrt(static_cast<double>(n))) / 2.0);
    return k < 1.0 ? 0 : static_cast<std::size_t>(k);
}

}  // namespace

double median_of_sorted(std::span<const double> sorted) {
    assert(!sorted.empty() && std::is_sorted(sorted.begin(), sorted.end()));
    const std::size_t n = sorted.size();
    return n % 2 == 1 ? sorted[n / 2] : (sorted[n / 2 - 1] + sorted[n / 2]) / 2.0;
}

double median(std::span<const double> samples) {
    check_samples(samples, "median");
    std::vector<double> values(samples.begin(), samples.end());
    return median_in_place(values);
}

Summary summarize(std::span<const double> samples) {
    const std::vector<double> sorted = sorted_copy(samples, "summary");
    const auto n = static_cast<double>(sorted.size());
    const double mean = std::accumulate(sorted.begin(), sorted.end(), 0.0) / n;
    // Two passes: the one-pass sum of squares cancels badly when the spread
    // is tiny next to the mean, which is the case for steady timings.
    double squares = 0.0;
    for (const double x : sorted) {
        squares += (x - mean) * (x - mean);
    }
    return Summary{
        .median = median_of_sorted(sorted),
        .mean = mean,
        .min = sorted.front(),
        .max = sorted.back(),
        .stddev = sorted.size() > 1 ? std::sqrt(squares / (n - 1.0)) : 0.0,
        .count = sorted.size(),
    };
}

void check_confidence(double confidence, const char* what) {
    if (!(confidence > 0.0 && confidence < 1.0)) {
        throw InputError(std::string(what) + ": confidence " + std::to_string(confidence) +
                         " is not between 0 and 1");
    }
}

std::size_t median_ci_min_samples(double confidence) {
    check_confidence(confidence, "median interval");
    std::size_t n = 1;
    while (median_ci_lower_rank(n, confidence) == 0) {
        ++n;
    }
    return n;
}

Interval median_confidence_interval_of_sorted(std::span<const double> sorted, double confidence) {
    assert(!sorted.empty() && std::is_sorted(sorted.begin(), sorted.end()));
    check_confidence(confidence, "median interval");
    const std::size_t n = sorted.size();
    const std::size_t k = std::max<std::size_t>(median_ci_lower_rank(n, confidence), 1);
    return Interval{.low = sorted[k - 1], .high = sorted[n - k]};
}

Interval median_confidence_interval(std::span<const double> samples, double confidence) {
    return median_confidence_interval_of_sorted(sorted_copy(samples, "median interval"), confidence);
}

double relative_half_width(const Interval& ci, double median) {
    if (median == 0.0) {
        return std::numeric_limits<double>::infinity();
    }
    return (ci.high - ci.low) / 2.0 / std::abs(median);
}

void SortedSamples::add(double sample) {
    if (!std::isfinite(sample)) throw InputError("sorted samples: a sample is not a finite number");
    sorted_.insert(std::upper_bound(sorted_.begin(), sorted_.end(), sample), sample);
}

double SortedSamples::noise(double confidence) const {
    return relative_half_width(median_confidence_interval_of_sorted(sorted_, confidence), median());
}

std::vector<std::size_t> mad_outliers(std::span<const double> samples, double k) {
    check_samples(samples, "outliers");
    if (!(k > 0.0)) {
        throw InputError("outliers: the MAD multiple must be positive, not " + std::to_string(k));
    }
    std::vector<double> scratch(samples.begin(), samples.end());
    const double centre = median_in_place(scratch);
    std::transform(samples.begin(), samples.end(), scratch.begin(),
                   [centre](double x) { return std::abs(x - centre); });
    const double limit = k * 1.4826 * median_in_place(scratch);
    std::vector<std::size_t> outliers;
    for (std::size_t i = 0; i < samples.size(); ++i) {
        if (std::abs(samples[i] - centre) > limit) {
            outliers.push_back(i);
        }
    }
    return outliers;
}

double drift(std::span<const double> samples_in_order) {
    check_samples(samples_in_order, "drift");
    const std::size_t half = samples_in_order.size() / 2;
    if (half == 0) {
        throw InputError("drift: needs at least two samples");
    }
    const double first = median(samples_in_order.first(half));
    if (first == 0.0) {
        throw InputError("drift: the first half's median is 0");
    }
    return median(samples_in_order.last(half)) / first - 1.0;
}

RankTest mann_whitney_u(std::span<const double> a, std::span<const double> b) {
    check_samples(a, "Mann-Whitney U");
    check_samples(b, "Mann-Whitney U");
    std::vector<std::pair<double, bool>> pooled;  // value, comes from a
    pooled.reserve(a.size() + b.size());
    for (const double x : a) pooled.emplace_back(x, true);
    for (const double x : b) pooled.emplace_back(x, false);
    std::sort(pooled.begin(), pooled.end());

    // Tied values share the average of the ranks they span.
    double a_rank_sum = 0.0, tie_term = 0.0;
    for (std::size_t first = 0; first < pooled.size();) {
        std::size_t last = first;
        while (last < pooled.size() && pooled[last].first == pooled[first].first) ++last;
        const double tied = static_cast<double>(last - first);
        const double rank = (static_cast<double>(first + 1) + static_cast<double>(last)) / 2.0;
        for (std::size_t i = first; i < last; ++i) {
            if (pooled[i].second) a_rank_sum += rank;
        }
        tie_term += tied * tied * tied - tied;
        first = last;
    }

    const auto n1 = static_cast<double>(a.size()), n2 = static_cast<double>(b.size());
    const double n = n1 + n2;
    const double u1 = a_rank_sum - n1 * (n1 + 1.0) / 2.0;
    const double u = std::max(u1, n1 * n2 - u1);
    const double variance = n1 * n2 / 12.0 * ((n + 1.0) - tie_term / (n * (n - 1.0)));
    // All samples tied: the variance is 0 up to rounding, which may leave it
    // just below 0.
    if (!(variance > 0.0)) {
        return RankTest{.u = u1, .p_value = 1.0};
    }
    const double z = (u - n1 * n2 / 2.0 - 0.5) / std::sqrt(variance);
    return RankTest{.u = u1, .p_value = std::min(1.0, 2.0 * normal_upper_tail(z))};
}

}  // namespace litbench
