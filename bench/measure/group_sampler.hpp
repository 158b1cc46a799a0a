#pragma once
// Samples the variants of one comparison group interleaved, in a shuffled
// order each round, so machine drift hits them alike. Each sample is a batch
// of K back-to-back frames, K calibrated after warm-up so a sample is well
// above timer resolution and per-sample overhead; each member stops on its
// own precision (StoppingRule).
#include <cstdint>
#include <vector>

#include "measure/stopping_rule.hpp"
#include "measure/timer_mode.hpp"

namespace litbench {

class CaseRenderer;

struct SamplingSettings {
    StoppingSettings stopping;
    double sample_target_s = 0.01;  // one batch lasts at least this long
    double warmup_max_s = 2.0;
    int warmup_max_batches = 30;
    std::uint32_t seed = 1;  // the shuffle: reproducible orders
};

struct MemberSamples {
    std::vector<double> ns_per_frame;                  // in the order they were taken
    std::vector<std::pair<double, double>> noise_history;  // (measuring s, relative CI half-width)
    StopDecision decision;
    int frames_per_sample = 1;
    int warmup_batches = 0;
    double warmup_s = 0;
    double measuring_s = 0;  // time inside measured batches
    std::size_t query_stalls = 0;
};

struct GroupSamples {
    std::vector<MemberSamples> members;
    double wall_s = 0;          // the interleaved loop, start to glFinish
    double busy_fraction = 0;   // summed sample time over wall_s: the wall-clock cross-check
};

GroupSamples sample_group(const std::vector<const CaseRenderer*>& members, TimerMode mode, const SamplingSettings& settings);

// Warm-up until first-use effects are gone: single frames, fenced by
// glFinish, until the last two are within 15% of the fastest seen (at least
// three frames, two for frames over 100 ms; or the caps are hit). Returns the
// wall times, ns.
std::vector<double> warm_up(const CaseRenderer& renderer, const SamplingSettings& settings);
bool warmed_up(const std::vector<double>& frame_ns);

}  // namespace litbench
