#include "results/frame_times.hpp"

#include "results/readable.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <vector>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

// P(B <= j) for B ~ Binomial(n, p), j = 0..n, each term from lgamma so that
// no factor under- or overflows at thousands of samples.
std::vector<double> binomial_cdf(std::size_t n, double p) {
    const auto count = static_cast<double>(n);
    const double log_n_factorial = std::lgamma(count + 1.0);
    std::vector<double> cdf(n + 1);
    double sum = 0.0;
    for (std::size_t j = 0; j <= n; ++j) {
        const auto k = static_cast<double>(j);
        const double log_pmf = log_n_factorial - std::lgamma(k + 1.0) - std::lgamma(count - k + 1.0) +
                               k * std::log(p) + (count - k) * std::log1p(-p);
        sum += std::exp(log_pmf);
        cdf[j] = std::min(sum, 1.0);
    }
    return cdf;
}

std::string level_key(double level, const char* suffix) {
    return fmt::format("p{}{}", static_cast<int>(std::lround(level * 100.0)), suffix);
}

}  // namespace

double quantile_of_sorted(std::span<const double> sorted, double p) {
    assert(!sorted.empty() && std::is_sorted(sorted.begin(), sorted.end()) && p >= 0.0 && p <= 1.0);
    const double h = static_cast<double>(sorted.size() - 1) * p;
    const auto below = static_cast<std::size_t>(std::floor(h));
    if (below + 1 >= sorted.size()) return sorted.back();
    return sorted[below] + (h - static_cast<double>(below)) * (sorted[below + 1] - sorted[below]);
}

std::optional<Interval> quantile_confidence_interval_of_sorted(std::span<const double> sorted, double p,
                                                               double confidence) {
    assert(!sorted.empty() && std::is_sorted(sorted.begin(), sorted.end()) && p > 0.0 && p < 1.0);
    check_confidence(confidence, "percentile interval");
    const double tail = (1.0 - confidence) / 2.0;
    const std::size_t n = sorted.size();
    const std::vector<double> cdf = binomial_cdf(n, p);
    // x(l) <= q exactly when B >= l, and x(u) > q exactly when B <= u - 1:
    // l is the last rank whose P(B <= l - 1) stays within the tail, u the
    // first whose P(B <= u - 1) reaches 1 - tail.
    std::size_t low_rank = 0;
    while (low_rank < n && cdf[low_rank] <= tail) ++low_rank;
    std::size_t high_rank = 1;
    while (high_rank <= n && cdf[high_rank - 1] < 1.0 - tail) ++high_rank;
    if (low_rank == 0 || high_rank > n) return std::nullopt;
    return Interval{.low = sorted[low_rank - 1], .high = sorted[high_rank - 1]};
}

std::optional<SampleTimePercentiles> sample_time_percentiles(const CaseResult& c) {
    if (c.samples_ns.empty()) return std::nullopt;
    if (!std::ranges::all_of(c.samples_ns, [](double x) { return std::isfinite(x); }))
        throw InputError(fmt::format("{}: key 'samples_ns' holds a value that is not a finite number", c.id));
    std::vector<double> sorted = c.samples_ns;
    std::ranges::sort(sorted);
    SampleTimePercentiles result{.samples = sorted.size()};
    for (std::size_t i = 0; i < percentile_levels.size(); ++i) {
        const double level = percentile_levels[i];
        result.percentiles[i] = Percentile{.level = level,
                                           .value_ns = quantile_of_sorted(sorted, level),
                                           .ci_ns = quantile_confidence_interval_of_sorted(sorted, level)};
    }
    return result;
}

nlohmann::json to_json(const SampleTimePercentiles& found) {
    nlohmann::json out = nlohmann::json::object();
    for (const Percentile& p : found.percentiles) {
        out[level_key(p.level, "_ns")] = p.value_ns;
        if (!p.ci_ns) continue;
        out[level_key(p.level, "_low_ns")] = p.ci_ns->low;
        out[level_key(p.level, "_high_ns")] = p.ci_ns->high;
    }
    return out;
}

std::string percentiles_ms_text(const SampleTimePercentiles& found) {
    std::string text;
    for (const Percentile& p : found.percentiles) text += (text.empty() ? "" : " / ") + readable(p.value_ns * 1e-6);
    return text;
}

}  // namespace litbench
