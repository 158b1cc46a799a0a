#pragma once
// When to stop sampling a variant. Each sample is the time of one batch of
// frames in ns; the noise after each sample is the relative half-width of the
// median's 95% confidence interval (statistics.hpp). After every sample, in
// this order:
//
//   converged  at least min_samples samples and noise <= max_noise.
//   settled    the noise has stopped improving while above max_noise
//              (after nvbench's rule), by two tests that must both hold:
//              - long run: at least 4 * min_samples samples, and the noise is
//                still at least 80% of what it was at a quarter of the
//                samples, where a stable distribution would have halved it;
//              - short run: the noise after each of the last W samples, W =
//                max(min_samples, ceil(20% of the samples)), lies within a
//                band narrower than 5% of the current noise.
//              This catches a median that is ill-defined (two clock states
//              taking turns), where no number of samples narrows the interval.
//   timed_out  elapsed_s >= timeout_s; this alone may stop before min_samples.
//   none       keep sampling.
//
// Why two tests: the order-statistic interval is itself a noisy estimate
// (its width varies by about n^(-1/4) / 1.4 relative, 28% at 40 samples), so a
// short window alone often looks flat by chance. In simulations of stable
// heavy-tailed streams (log-normal with sigma 0.1, 0.5 and 1; Pareto with
// alpha 1.5; default settings, up to 3000 samples) the band alone, from
// 2 * min_samples samples on, settled 61 of 400 early; both tests together
// settled 23 of 1000, all before 600 samples, and still settled 100 of 100
// alternating two-state streams.
#include <cstddef>
#include <utility>
#include <vector>

#include "core/name_table.hpp"
#include "measure/statistics.hpp"

namespace litbench {

struct StoppingSettings {
    double max_noise = 0.01;
    std::size_t min_samples = 10;  // at least median_ci_min_samples(), 6
    double timeout_s = 5.0;
};

enum class StopReason { none, converged, timed_out, settled };

// Their names in results.json ("stop_reason"), summaries and messages.
inline constexpr NamedValue<StopReason> stop_reason_names[] = {
    {StopReason::converged, "converged"},
    {StopReason::timed_out, "timed out"},
    {StopReason::settled, "settled"},
    {StopReason::none, "running"},
};
inline const char* to_string(StopReason reason) { return name_of(stop_reason_names, reason); }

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
    // The same rule for a statistic computed elsewhere (the paired ratios of
    // a group): `noise` after the n-th observation, one call per observation.
    StopDecision add_noise(double noise, double elapsed_s);

    // In arrival order.
    const std::vector<double>& samples() const { return samples_; }
    // (elapsed_s, noise) after each sample, to chart precision against time.
    const std::vector<std::pair<double, double>>& noise_history() const { return noise_history_; }

private:
    bool settled() const;

    StoppingSettings settings_;
    std::vector<double> samples_;
    SortedSamples sorted_;
    std::vector<std::pair<double, double>> noise_history_;
};

}  // namespace litbench
