// The clustered estimates of statistics.hpp: each visit summarised by its
// median, the visits' medians combined on the log scale under Student's t.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <fmt/core.h>

#include "core/error.hpp"
#include "measure/statistics.hpp"
#include "measure/student_t.hpp"

namespace litbench {
namespace {

constexpr double infinity = std::numeric_limits<double>::infinity();
constexpr double z_975 = 1.959963984540054;

void check_clusters(const Clusters& clusters, const char* what) {
    if (clusters.empty()) throw InputError(fmt::format("{}: no samples", what));
    for (const auto& cluster : clusters) {
        if (cluster.empty()) throw InputError(fmt::format("{}: an empty cluster", what));
        // The estimate lives on the log scale: a time or a ratio of times is positive.
        for (const double x : cluster)
            if (!(std::isfinite(x) && x > 0)) throw InputError(fmt::format("{}: a sample is {}, not a positive finite number", what, x));
    }
}

// A clustered set's log estimate, its standard error and the degrees of
// freedom of that error; se is infinite where the set has no interval.
struct LogEstimate {
    double center = 0, se = infinity, df = 0;
};

LogEstimate log_estimate(const Clusters& clusters) {
    if (clusters.size() == 1) {
        const std::vector<double>& all = clusters.front();
        const double center = std::log(median(all));
        if (all.size() < median_ci_min_samples(0.95)) return {center};
        const Interval ci = median_confidence_interval(all, 0.95);
        return {center, (std::log(ci.high) - std::log(ci.low)) / (2 * z_975), static_cast<double>(all.size() - 1)};
    }
    std::vector<double> logs;
    for (const auto& cluster : clusters) logs.push_back(std::log(median(cluster)));
    const Summary s = summarize(logs);
    const double k = static_cast<double>(logs.size());
    return {s.mean, s.stddev / std::sqrt(k), k - 1};
}

// a - b on the log scale; Welch-Satterthwaite degrees of freedom (the sum
// where both errors are 0, which only identical constant sets give).
LogEstimate difference(const LogEstimate& a, const LogEstimate& b) {
    const double va = a.se * a.se, vb = b.se * b.se, v = va + vb;
    const double df = v > 0 ? v * v / (va * va / a.df + vb * vb / b.df) : a.df + b.df;
    return {a.center - b.center, std::sqrt(v), df};
}

Interval t_interval(const LogEstimate& e, double confidence) {
    if (!std::isfinite(e.se)) return {0.0, infinity};
    const double half = student_t_quantile(confidence, e.df) * e.se;
    return {std::exp(e.center - half), std::exp(e.center + half)};
}

LogEstimate checked_ratio(const Clusters& a, const Clusters& b) {
    check_clusters(a, "median ratio");
    check_clusters(b, "median ratio");
    return difference(log_estimate(a), log_estimate(b));
}

}  // namespace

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

double clustered_center(const Clusters& clusters) {
    check_clusters(clusters, "clustered median");
    return std::exp(log_estimate(clusters).center);
}

Estimate clustered_median(const Clusters& clusters, double confidence) {
    check_clusters(clusters, "clustered median");
    check_confidence(confidence, "clustered median");
    const LogEstimate e = log_estimate(clusters);
    Estimate out{.value = std::exp(e.center), .ci = t_interval(e, confidence), .log_se = e.se, .df = e.df};
    // One visit: the exact order-statistic interval rather than its normal approximation.
    if (clusters.size() == 1)
        out.ci = clusters.front().size() < median_ci_min_samples(confidence) ? Interval{0.0, infinity}
                                                                             : median_confidence_interval(clusters.front(), confidence);
    return out;
}

Ratio clustered_median_ratio(const Clusters& a, const Clusters& b, double confidence) {
    check_confidence(confidence, "median ratio");
    const LogEstimate d = checked_ratio(a, b);
    return {.value = std::exp(d.center), .ci = t_interval(d, confidence), .log_se = d.se, .df = d.df};
}

Interval interval_at(const Estimate& estimate, double confidence) {
    check_confidence(confidence, "interval");
    return t_interval({std::log(estimate.value), estimate.log_se, estimate.df}, confidence);
}

int visits_for_half_width(double visit_sd, double half_width, double confidence, int from, int most) {
    check_confidence(confidence, "visits needed");
    for (int k = std::max(from, 2); k <= most; ++k)
        if (student_t_quantile(confidence, k - 1) * visit_sd / std::sqrt(static_cast<double>(k)) < half_width) return k;
    return 0;
}

double clustered_ratio_p_value(const Clusters& a, const Clusters& b) {
    const LogEstimate d = checked_ratio(a, b);
    if (!std::isfinite(d.se)) return 1.0;
    if (d.se == 0) return d.center == 0 ? 1.0 : 0.0;
    return student_t_two_sided_p(d.center / d.se, d.df);
}

}  // namespace litbench
