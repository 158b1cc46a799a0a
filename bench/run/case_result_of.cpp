#include "run/case_result_of.hpp"

#include "measure/statistics.hpp"

namespace litbench {
namespace {

// Converged only when every visit converged; otherwise why the first that did not stopped.
StopReason combined(const std::vector<StopDecision>& visits) {
    for (const StopDecision& d : visits)
        if (d.reason != StopReason::converged) return d.reason;
    return StopReason::converged;
}

Estimate clustered(const std::vector<double>& values, const std::vector<int>& visits) {
    return clustered_median(split_by_cluster(values, visits));
}

// Times per frame of `draws` scene draws, as times per scene draw.
MemberSamples per_scene_draw(MemberSamples m, int draws) {
    for (double& x : m.ns_per_frame) x /= draws;
    return m;
}

void fill_statistics(CaseResult& r, const MemberSamples& m) {
    const Summary s = summarize(m.ns_per_frame);
    const Estimate median = clustered(m.ns_per_frame, m.visit_of);
    r.samples_ns = m.ns_per_frame;
    r.sample_visits = m.visit_of;
    r.noise_history = m.noise_history;
    // The estimate its interval is for (one estimate per case): not the pooled median.
    r.median_ns = median.value, r.mean_ns = s.mean, r.min_ns = s.min, r.ci_low_ns = median.ci.low, r.ci_high_ns = median.ci.high;
    r.noise = relative_half_width(median.ci, median.value);
    r.outliers = mad_outliers(m.ns_per_frame).size();
    r.drift = m.ns_per_frame.size() >= 2 ? drift(m.ns_per_frame) : 0;
    r.frames_per_sample = m.frames_per_sample;
    r.warmup_batches = m.warmup_batches;
    r.measuring_s = m.measuring_s;
    r.warmup_s = m.warmup_s;
}

void fill_ratios(CaseResult& r, const MemberSamples& m, const MemberSamples* baseline, const MemberSamples& anchor) {
    const BlockRatios to_anchor = block_ratios(m, anchor);
    r.anchor_blocks = to_anchor.ratios;
    r.block_visits = to_anchor.visit_of;
    if (!to_anchor.ratios.empty()) {
        const Estimate a = clustered(to_anchor.ratios, to_anchor.visit_of);
        r.anchor = AnchorRatio{.ratio = a.value, .low = a.ci.low, .high = a.ci.high};
    }
    if (!baseline) return;
    r.ratio_blocks = block_ratios(m, *baseline).ratios;
    if (r.ratio_blocks.empty()) return;
    const Estimate e = clustered(r.ratio_blocks, r.block_visits);
    r.ratio = e.value, r.ratio_low = e.ci.low, r.ratio_high = e.ci.high;
    r.ratio_noise = relative_half_width(e.ci, e.value);
    r.ratio_log_se = e.log_se, r.ratio_df = e.df;
}

}  // namespace

CaseResult case_result_of(CaseResult r, const GroupMeasurement& group, std::size_t member) {
    const GroupSamples& samples = *group.samples;
    r.stop_reason = combined(samples.visit_decisions);
    const MemberSamples m = per_scene_draw(samples.members[member], group.draws_per_frame);
    fill_statistics(r, m);
    const bool is_baseline = member == group.baseline;
    const MemberSamples baseline = per_scene_draw(samples.members[group.baseline], group.draws_per_frame);
    fill_ratios(r, m, is_baseline ? nullptr : &baseline, per_scene_draw(samples.anchor(), group.anchor_draws_per_frame));
    // The statistic that steered sampling is the one held to --max-noise.
    const bool alone = samples.members.size() == 2;  // one member and the anchor
    r.noisy = (is_baseline || alone ? r.noise : r.ratio_noise) > group.max_noise;
    return r;
}

}  // namespace litbench
