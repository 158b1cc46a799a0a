#include "measure/statistics.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>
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

void check_confidence(double confidence, const char* what) {
    if (!(confidence > 0.0 && confidence < 1.0)) {
        throw InputError(std::string(what) + ": confidence " + std::to_string(confidence) +
                         " is not between 0 and 1");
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

// Type 7 (linear interpolation) quantile, the default of R and numpy.
double quantile_of_sorted(std::span<const double> sorted, double p) {
    assert(!sorted.empty() && p >= 0.0 && p <= 1.0);
    const double h = p * static_cast<double>(sorted.size() - 1);
    const auto below = static_cast<std::size_t>(std::floor(h));
    const std::size_t above = std::min(below + 1, sorted.size() - 1);
    return sorted[below] + (h - static_cast<double>(below)) * (sorted[above] - sorted[below]);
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

namespace {

constexpr int bootstrap_resamples = 2000;

void check_clusters(const Clusters& clusters, const char* what) {
    if (clusters.empty()) throw InputError(std::string(what) + ": no samples");
    for (const auto& c : clusters) check_samples(c, what);
}

using Weighted = std::vector<std::pair<double, double>>;  // value, weight

// The value where the cumulative weight reaches half; on an exact tie of
// the halves, the mean of the two values beside it (as the median of an
// even count).
double weighted_median_in_place(Weighted& values) {
    assert(!values.empty());
    std::sort(values.begin(), values.end());
    double total = 0;
    for (const auto& v : values) total += v.second;
    double below = 0;
    for (std::size_t i = 0; i < values.size(); ++i) {
        below += values[i].second;
        const double excess = below - total / 2;
        if (std::abs(excess) <= 1e-12 * total && i + 1 < values.size()) return (values[i].first + values[i + 1].first) / 2;
        if (excess > 0) return values[i].first;
    }
    return values.back().first;
}

void add_cluster(Weighted& out, std::span<const double> cluster) {
    for (const double v : cluster) out.emplace_back(v, 1.0 / static_cast<double>(cluster.size()));
}

// Draws one two-level resample of `clusters` and returns its
// cluster-weighted median. Not std::uniform_int_distribution: its algorithm
// differs between standard libraries, and the bias of a modulo of 64 bits is negligible.
class ClusterResampler {
public:
    explicit ClusterResampler(const Clusters& clusters) : clusters_(&clusters) {
        std::size_t n = 0;
        for (const auto& c : clusters) n += c.size();
        scratch_.reserve(n);
    }
    double operator()(std::mt19937_64& random) {
        scratch_.clear();
        for (std::size_t i = 0; i < clusters_->size(); ++i) {
            const auto& cluster = (*clusters_)[random() % clusters_->size()];
            const double weight = 1.0 / static_cast<double>(cluster.size());
            for (std::size_t j = 0; j < cluster.size(); ++j) scratch_.emplace_back(cluster[random() % cluster.size()], weight);
        }
        return weighted_median_in_place(scratch_);
    }

private:
    const Clusters* clusters_;
    Weighted scratch_;
};

Interval percentile_interval(std::vector<double>& resampled, double confidence) {
    std::sort(resampled.begin(), resampled.end());
    const double tail = (1.0 - confidence) / 2.0;
    return {.low = quantile_of_sorted(resampled, tail), .high = quantile_of_sorted(resampled, 1.0 - tail)};
}

// Resampling K clusters from themselves underestimates the variance of their
// mean by (K - 1) / K; with the few visits a run affords (3 in the main
// job) that left A/A copies called different about twice as often as the
// confidence allows. The interval is widened about the estimate to undo it.
double cluster_widening(std::size_t clusters) {
    if (clusters < 2) return 1.0;
    const double k = static_cast<double>(clusters);
    return std::sqrt(k / (k - 1.0));
}

Interval widened_for_clusters(Interval ci, double estimate, std::size_t clusters) {
    const double widen = cluster_widening(clusters);
    return {.low = estimate - (estimate - ci.low) * widen, .high = estimate + (ci.high - estimate) * widen};
}

// Fixed so that a report can be regenerated bit for bit.
std::mt19937_64 bootstrap_random() { return std::mt19937_64(0x6c6974'62656e6368ULL); }

}  // namespace

double cluster_weighted_median(const Clusters& clusters) {
    Weighted all;
    for (const auto& c : clusters) add_cluster(all, c);
    return weighted_median_in_place(all);
}

std::vector<double> pooled(const Clusters& clusters) {
    std::vector<double> all;
    for (const auto& c : clusters) all.insert(all.end(), c.begin(), c.end());
    return all;
}

Clusters split_by_cluster(std::span<const double> values, std::span<const int> cluster_of) {
    if (values.size() != cluster_of.size())
        throw InputError(fmt::format("clusters: {} samples but {} cluster labels", values.size(), cluster_of.size()));
    Clusters clusters;
    for (std::size_t i = 0; i < values.size(); ++i) {
        if (cluster_of[i] < 0) throw InputError(fmt::format("clusters: negative cluster label {}", cluster_of[i]));
        const auto c = static_cast<std::size_t>(cluster_of[i]);
        if (clusters.size() <= c) clusters.resize(c + 1);
        clusters[c].push_back(values[i]);
    }
    std::erase_if(clusters, [](const auto& c) { return c.empty(); });
    return clusters;
}

Estimate clustered_median(const Clusters& clusters, double confidence) {
    check_clusters(clusters, "clustered median");
    check_confidence(confidence, "clustered median");
    std::vector<double> all = pooled(clusters);
    // Too few values for any interval at this confidence: claim none.
    if (all.size() < median_ci_min_samples(confidence))
        return {cluster_weighted_median(clusters), {0.0, std::numeric_limits<double>::infinity()}};
    if (clusters.size() == 1) return {median(all), median_confidence_interval(all, confidence)};
    std::mt19937_64 random = bootstrap_random();
    ClusterResampler resample(clusters);
    std::vector<double> medians(bootstrap_resamples);
    for (double& m : medians) m = resample(random);
    const double estimate = cluster_weighted_median(clusters);
    return {estimate, widened_for_clusters(percentile_interval(medians, confidence), estimate, clusters.size())};
}

namespace {

// `resamples` two-level replicates of the ratio of a's median to b's, from the fixed seed.
std::vector<double> ratio_replicates(const Clusters& a, const Clusters& b, int resamples) {
    std::mt19937_64 random = bootstrap_random();
    ClusterResampler resample_a(a), resample_b(b);
    std::vector<double> ratios(static_cast<std::size_t>(resamples));
    for (double& r : ratios) {
        // Two statements: within one expression the order of the draws would be the compiler's.
        const double numerator = resample_a(random);
        r = numerator / resample_b(random);
    }
    return ratios;
}

bool has_ratio_interval(const Clusters& a, const Clusters& b, double confidence) {
    const std::size_t least = median_ci_min_samples(confidence);
    return pooled(a).size() >= least && pooled(b).size() >= least;
}

double checked_ratio(const Clusters& a, const Clusters& b) {
    check_clusters(a, "median ratio");
    check_clusters(b, "median ratio");
    const double b_median = cluster_weighted_median(b);
    if (b_median == 0.0) throw InputError("median ratio: the second set's median is 0");
    return cluster_weighted_median(a) / b_median;
}

}  // namespace

Ratio clustered_median_ratio(const Clusters& a, const Clusters& b, double confidence) {
    const double estimate = checked_ratio(a, b);
    check_confidence(confidence, "median ratio");
    if (!has_ratio_interval(a, b, confidence)) return Ratio{.value = estimate, .ci = {0.0, std::numeric_limits<double>::infinity()}};
    std::vector<double> ratios = ratio_replicates(a, b, bootstrap_resamples);
    return Ratio{.value = estimate,
                 .ci = widened_for_clusters(percentile_interval(ratios, confidence), estimate, std::min(a.size(), b.size()))};
}

// The widened interval's lower end is e - (e - q) * w for the replicates'
// quantile q, so it clears 1 exactly when q > e - (e - 1) / w: the p-value is
// twice the share of replicates at or beyond that point (the upper end likewise).
double clustered_ratio_p_value(const Clusters& a, const Clusters& b, int resamples) {
    const double estimate = checked_ratio(a, b);
    if (resamples < 1) throw InputError(fmt::format("median ratio: {} resamples", resamples));
    if (!has_ratio_interval(a, b, 0.95) || estimate == 1.0) return 1.0;
    const double point = estimate - (estimate - 1.0) / cluster_widening(std::min(a.size(), b.size()));
    const std::vector<double> ratios = ratio_replicates(a, b, resamples);
    const auto beyond = std::count_if(ratios.begin(), ratios.end(), [&](double r) { return estimate > 1 ? r <= point : r >= point; });
    return std::min(1.0, 2.0 * static_cast<double>(beyond + 1) / static_cast<double>(resamples + 1));
}

Ratio median_ratio(std::span<const double> a, std::span<const double> b, double confidence) {
    return clustered_median_ratio(Clusters{{a.begin(), a.end()}}, Clusters{{b.begin(), b.end()}}, confidence);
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
