#include "measure/stopping_rule.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <string>

#include "core/error.hpp"
#include "measure/statistics.hpp"

namespace litbench {
namespace {

constexpr double noise_confidence = 0.95;
constexpr double settled_band = 0.05;
constexpr double settled_window_fraction = 0.2;
// Noise now over noise at a quarter of the samples; 0.5 for a stable distribution.
constexpr double settled_quarter_ratio = 0.8;

}  // namespace

StoppingRule::StoppingRule(StoppingSettings settings) : settings_(settings) {
    if (!(settings_.max_noise > 0.0)) {
        throw InputError("stopping rule: max noise must be positive, not " + std::to_string(settings_.max_noise));
    }
    // Fewer samples have no 95% interval at all; the {min, max} fallback of
    // one sample has zero width and would "converge" at once.
    const std::size_t least = median_ci_min_samples(noise_confidence);
    if (settings_.min_samples < least) {
        throw InputError("stopping rule: min samples must be at least " + std::to_string(least) + ", not " +
                         std::to_string(settings_.min_samples));
    }
    if (!(settings_.timeout_s > 0.0)) {
        throw InputError("stopping rule: timeout must be positive, not " + std::to_string(settings_.timeout_s) +
                         " s");
    }
}

StopDecision StoppingRule::add(double sample, double elapsed_s) {
    if (!std::isfinite(sample)) {
        throw InputError("stopping rule: a sample is not a finite number");
    }
    samples_.push_back(sample);
    sorted_.add(sample);
    return add_noise(sorted_.noise(noise_confidence), elapsed_s);
}

StopDecision StoppingRule::add_noise(double noise, double elapsed_s) {
    assert(noise_history_.empty() || elapsed_s >= noise_history_.back().first);
    noise_history_.emplace_back(elapsed_s, noise);
    if (noise_history_.size() >= settings_.min_samples && noise <= settings_.max_noise) {
        return {StopReason::converged, noise};
    }
    if (settled()) {
        return {StopReason::settled, noise};
    }
    if (elapsed_s >= settings_.timeout_s) {
        return {StopReason::timed_out, noise};
    }
    return {StopReason::none, noise};
}

bool StoppingRule::settled() const {
    const std::size_t n = noise_history_.size();
    const double current = noise_history_.back().second;
    if (n < 4 * settings_.min_samples || !std::isfinite(current) || current <= settings_.max_noise) {
        return false;
    }
    if (current < settled_quarter_ratio * noise_history_[n / 4 - 1].second) {
        return false;
    }
    const auto window = std::max(settings_.min_samples,
                                 static_cast<std::size_t>(std::ceil(settled_window_fraction * static_cast<double>(n))));
    const auto [low, high] = std::minmax_element(noise_history_.end() - static_cast<std::ptrdiff_t>(window),
                                                 noise_history_.end(),
                                                 [](const auto& x, const auto& y) { return x.second < y.second; });
    return high->second - low->second < settled_band * current;
}

}  // namespace litbench
