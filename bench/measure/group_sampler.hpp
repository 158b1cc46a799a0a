#pragma once
// Samples the members of one comparison group in paired rounds. A round takes
// one batch of every member; two rounds make a block, the second in the
// reverse order of the first (ABBA), each block's order shuffled, so no member
// is always first or always after the same neighbour. A member's ratio to the
// baseline is the median of its per-block ratios (the faster of its two
// batches over the faster of the baseline's two, milliseconds apart: see
// block_ratio), so drift slower than a block cancels. The group stops
// together: no member ever samples alone.
//
// A group is measured in one or more visits spread over the run; each visit
// gets freshly allocated renderers (buffers, targets), warms them up, and
// samples until its own rule stops. Members past `compared` (the anchor) are
// sampled in every round but do not steer the rule.
#include <cstdint>
#include <string>
#include <vector>

#include "measure/statistics.hpp"
#include "measure/stopping_rule.hpp"
#include "measure/timer_mode.hpp"

namespace litbench {

class CaseRenderer;

struct SamplingSettings {
    StoppingSettings stopping;  // for the whole measurement; split over the visits
    // A batch of frames lasts about this long. 1 ms: a frame of a millisecond
    // or more is its own sample, so the batch size cannot change between
    // runs of frames near a boundary (24 of 128 cases did at 10 ms, and
    // batch size moves per-frame times on drivers that overlap frames);
    // sub-millisecond frames (a GPU's) are batched so that fences and
    // queries stay small against the batch.
    double sample_target_s = 0.001;
    // Warm-up caps: the paired rounds' medians shrug off a slow first block,
    // so warming up need not chase every last first-use cost. The time cap
    // is also at most a quarter of what one visit may measure: on a 235 ms
    // frame (64 lights on llvmpipe) three warm-up frames cost as much as the
    // main job's whole visit, and warm-up was 5% of its run. (On llvmpipe
    // the first full frame after the renderer's first one is no slower than
    // the next: run/sweep_runner.cpp.)
    double warmup_max_s = 0.5;
    int warmup_max_batches = 10;
    std::uint32_t seed = 1;  // the shuffle: reproducible orders
    int visits = 1;
};

// What one visit of a group may spend and must reach: the precision target is
// max_noise * sqrt(visits), so that the visits together reach about
// max_noise; the timeout and the minimum count are split evenly, the minimum
// never below what a 95% order-statistic interval needs.
StoppingSettings visit_stopping(const SamplingSettings& settings);

struct MemberSamples {
    std::vector<double> ns_per_frame;  // one per round, in the order taken
    std::vector<int> visit_of;         // the visit (0-based) of each sample
    std::vector<std::pair<double, double>> noise_history;  // (measuring s, noise of its steering statistic)
    int frames_per_sample = 0;         // the group's, calibrated in its first visit and kept after
    int warmup_batches = 0;
    double warmup_s = 0;
    double measuring_s = 0;  // time inside measured batches
    std::size_t query_stalls = 0;
};

struct GroupSamples {
    std::vector<MemberSamples> members;  // the group's members in their order, then the anchor
    std::vector<StopDecision> visit_decisions;
    // The anchor workload, sampled last in every round of every group.
    const MemberSamples& anchor() const { return members.back(); }
};

// One block's ratio of a member to a reference member, from each one's two
// batches (rounds 2k and 2k+1, ABBA): the faster batch of one over the faster
// of the other. Interruptions are what makes a batch slow on a shared
// machine: on the 2-core build machine 15 to 25% of 7-9 ms frames took
// 50 to 140% longer (a rasterizer thread preempted), and with the sum of the
// two batches most blocks held one, so block ratios of identical code spread
// by 7.3% (median over 60 A/A copies); with the faster batch of each, 3.8%,
// and the worst copy's median went from 4.9% to 2.4% off. Drift between two
// rounds milliseconds apart is negligible, so pairing still cancels the
// machine's drift over a run.
double block_ratio(double member_first, double member_second, double reference_first, double reference_second);

// Per-block ratios of a member to a reference member, with the visit of each
// block: rounds 2k and 2k+1 of a visit form block k; an odd last round is left out.
struct BlockRatios {
    std::vector<double> ratios;
    std::vector<int> visit_of;
};
BlockRatios block_ratios(const MemberSamples& member, const MemberSamples& reference);

// A batch's time as a member's sample, checked as checked_elapsed_ns does,
// with the batch (`frames` frames, sized to --sample-ms) and what to try.
double checked_batch_ns(double batch_ns, TimerMode mode, const std::string& case_id, int frames, const SamplingSettings& settings);

class GroupSampler {
public:
    // The group's members steer the stopping rule; the anchor, sampled
    // after them in every round, does not. The ids name them in a timer failure.
    struct Layout {
        std::vector<std::string> member_ids;
        std::size_t baseline = 0;  // indexes member_ids
        std::string anchor_id;
    };
    GroupSampler(Layout layout, SamplingSettings settings);

    // One visit with freshly made renderers, one per member, in member order.
    void visit(const std::vector<const CaseRenderer*>& renderers, TimerMode mode);
    const GroupSamples& samples() const { return samples_; }
    int visits_done() const { return static_cast<int>(samples_.visit_decisions.size()); }

private:
    void calibrate(const std::vector<const CaseRenderer*>& renderers);
    std::vector<double> steering_values(std::size_t member, std::size_t first_round) const;

    std::vector<std::string> member_ids_;
    std::size_t compared_, baseline_;
    SamplingSettings settings_;
    GroupSamples samples_;
    std::vector<SortedSamples> pooled_;
};

// Warm-up until first-use effects are gone: single frames, fenced by
// glFinish, until the last two are each within 15% of the fastest seen (at
// least two frames of any length: the caller drew the first, with its
// compile), or a cap is hit: warmup_max_batches frames, or warmup_max_s but
// at most a quarter of the visit's timeout, checked before each frame.
// Returns the wall times, ns (tests/warm_up_test.cpp).
std::vector<double> warm_up(const CaseRenderer& renderer, const SamplingSettings& settings);
bool warmed_up(const std::vector<double>& frame_ns);

// Frames per batch for a group whose median member takes `frame_ns` a frame:
// the power of two that brings a batch nearest to `target_ns` (on a log scale).
int frames_per_batch(double target_ns, double frame_ns);

}  // namespace litbench
