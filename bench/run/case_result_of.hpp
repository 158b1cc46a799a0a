#pragma once
// A finished group's numbers for one member, from its samples alone: its
// statistics per scene draw, its ratios to the baseline and to the anchor,
// the stop reason and whether it is noisier than asked. No GL: the sweep
// runner adds the CPU clock, the counts and the scores after it.
#include <cstddef>

#include "measure/group_sampler.hpp"
#include "results/case_result.hpp"

namespace litbench {

struct GroupMeasurement {
    const GroupSamples* samples = nullptr;
    std::size_t baseline = 0;          // indexes samples->members
    int draws_per_frame = 1;           // the group's: its times are per frame of this many scene draws
    int anchor_draws_per_frame = 1;    // the anchor's, the run's
    double max_noise = 0;              // --max-noise: what the steering statistic is held to
};

// `described` is the member as the run knows it (ids, size, clock); the
// result is it with every number its samples give.
CaseResult case_result_of(CaseResult described, const GroupMeasurement& group, std::size_t member);

}  // namespace litbench
