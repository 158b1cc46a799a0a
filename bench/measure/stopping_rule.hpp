#pragma once
// When to stop sampling a variant. Each sample is the time of one batch of
// frames in ns; the noise after each sample is the relative half-width of the
// median's 95% confidence interval (statistics.hpp). After every sample, in
// this order:
//
//   converged  at least min_samples samples and noise <= max_noise.
//   settled    the noise has stopped improving while above max_noise
//              (nvbench's rule): at least 2 * min_samples samples, and the
//              noise after each of the last W samples, W = max(min_samples,
//              ceil(20% of the samples)), lies within a band narrower than 5%
//              of the current noise. Samples from a stable distribution shrink
//              the interval like 1/sqrt(n), by about 11% over such a window,
//              so they never settle: settling needs a distribution whose
//              median is ill-defined (two clock states taking turns), where
//              more samples will not help.
//   timed_out  elapsed_s >= timeout_s; this alone may stop before min_samples.
//   none       keep sampling.
//
// A band rather than the change between the window's two ends, because the
// order-statistic interval jumps by one sample spacing at each add and two
// ends can agree by chance while the trend is still falling.
#include <cstddef>
#include <utility>
#include <vector>

namespace litbench {

struct StoppingSettings {
    double max_noise = 0.01;
    std::size_t min_samples = 10;  // at least median_ci_min_samples(), 6
    double timeout_s = 5.0;
};

enum class StopReason { none, converged, timed_out, settled };

struct StopDecision {
    StopReason reason = StopReason::none;
    double noise = 0;  // relative half-width of the median's 95% interval
};

class StoppingRule {
public:
    // InputError on settings that could stop on a meaningless interval.
    explicit StoppingRule(StoppingSettings settings);

    // elapsed_s: the measuring time spent so far, including this sample; it
    // must not decrease. Adding costs O(n): the samples are kept sorted.
    StopDecision add(double sample, double elapsed_s);

    // In arrival order.
    const std::vector<double>& samples() const { return samples_; }
    // (elapsed_s, noise) after each sample, to chart precision against time.
    const std::vector<std::pair<double, double>>& noise_history() const { return noise_history_; }

private:
    bool settled() const;

    StoppingSettings settings_;
    std::vector<double> samples_;
    std::vector<double> sorted_;
    std::vector<std::pair<double, double>> noise_history_;
};

}  // namespace litbench
