#pragma once
// One case of a run: every number the report shows of it (run/ fills it in,
// results.json keeps it through case_json.cpp's table).
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "measure/stopping_rule.hpp"
#include "measure/timer_mode.hpp"
#include "program/instruction_mix.hpp"
#include "spec/variant_spec.hpp"

namespace litbench {

// A case's ratio over earlier runs of it in the history (same device, settings
// and source hashes): their geometric mean and the 95% prediction interval of
// one more run's ratio (history/run_spread.hpp); runs 0 where the history
// holds fewer than 3 of them.
struct AcrossRuns {
    int runs = 0;
    double ratio = 1, low = 1, high = 1;
    // This run's ratio fell outside that interval while the machine's state
    // differed from its history: measured in that machine state.
    bool in_machine_state = false;
    bool operator==(const AcrossRuns&) const = default;
};

struct ReferenceScore {
    double max_abs = 0, p99_abs = 0, mean_abs = 0;
    double psnr_db = 0;  // infinite for a perfect match
    bool operator==(const ReferenceScore&) const = default;
};

struct AnchorRatio {
    double ratio = 0, low = 0, high = 0;
    bool operator==(const AnchorRatio&) const = default;
};

// Pipeline statistics of one frame counted outside the measured batches, each
// mesh drawn once, and the costs derived from them and the case's median.
struct FrameCounts {
    std::uint64_t vertex_invocations = 0, fragment_invocations = 0;
    std::uint64_t clipping_input_primitives = 0, clipping_output_primitives = 0;
    std::uint64_t covered_pixels = 0;  // of the G-buffer: pixels some mesh covers
    // Fragment invocations times the lights each one's draw loops over, summed
    // over the draws (PipelineCounts::light_fragments): fragments * lights
    // unless lights are culled per draw.
    std::uint64_t light_fragments = 0;
    // 0 where a count needed is 0 (no lights, nothing covered).
    double ns_per_fragment = 0, ns_per_fragment_light = 0;
    double overdraw = 0;  // fragment invocations per covered pixel
    bool operator==(const FrameCounts&) const = default;
};

struct CaseResult {
    std::string id, variant, family, scene, group, baseline;
    std::map<std::string, std::string> axes;
    int width = 0, height = 0;

    // The primary clock and its precision.
    TimerMode clock = TimerMode::wall;
    std::vector<double> samples_ns;  // per frame, in sampling order
    std::vector<std::pair<double, double>> noise_history;  // (measuring s, noise)
    double median_ns = 0, mean_ns = 0, min_ns = 0, ci_low_ns = 0, ci_high_ns = 0;
    double noise = 0;  // relative half-width of the median's 95% CI
    StopReason stop_reason = StopReason::none;
    bool noisy = false;
    std::size_t outliers = 0;
    double drift = 0;
    int frames_per_sample = 1, warmup_batches = 0;
    double measuring_s = 0, warmup_s = 0, compile_s = 0;

    // Google Benchmark, the second clock.
    double cpu_wall_ns = 0, cpu_time_ns = 0, submit_ns = 0;
    std::int64_t cpu_iterations = 0;

    // Against the group's baseline (1 for the baseline itself): the median of
    // the per-block ratios of paired rounds (its clustered estimate), its CI a t interval over the visits.
    double ratio = 1, ratio_low = 1, ratio_high = 1;
    double ratio_noise = 0;  // relative half-width of the ratio's CI
    // The ratio's spread on the log scale (statistics.hpp's Estimate): none known by default.
    double ratio_log_se = std::numeric_limits<double>::infinity(), ratio_df = 0;

    // Visits: the group was measured in this many stretches spread over the run.
    int visits = 1;
    std::vector<int> sample_visits;  // the visit of each of samples_ns
    // Per block of two paired rounds, with the visit of each block: the ratio
    // to the group's baseline (empty for the baseline) and to the anchor.
    std::vector<double> ratio_blocks, anchor_blocks;
    std::vector<int> block_visits;
    // Time relative to the anchor workload measured in the same rounds, with
    // its 95% interval; none where the case had no anchor (older results, a
    // hand-made file).
    std::optional<AnchorRatio> anchor;
    std::string source_hash;  // of the assembled GLSL: tells compare whether a baseline changed
    bool aa_copy = false;     // a byte-identical copy of the group's baseline (run --aa)
    bool cpu_bound = false;   // submitting a frame costs most of its timed frame, or its group never scaled with its work
    int draws_per_frame = 1;  // each mesh drawn this many times per frame to make the GPU's work dominate; times are per draw

    // Against the float64 reference; none where the run did not score (--no-reference).
    std::optional<ReferenceScore> reference;
    bool pareto = false;  // no other variant of the family on this scene is both faster and more accurate

    // None where the driver has no pipeline statistics queries, or counted
    // no fragments.
    std::optional<FrameCounts> counts;
    std::uint64_t lights = 0;  // drawn in the case
    // The variant's per-draw light lists: a culled case shades fewer lights
    // per fragment than it draws (light_fragments counts those it shades).
    LightCulling light_culling = LightCulling::none;
    // Its variant's light count is compiled into the fragment code
    // (draw/variant_mix.hpp): each count of a light sweep is its own code.
    bool light_count_in_code = false;
    // GL_ARB_shader_clock around the lighting code of an instrumented build
    // of the same program (run --shader-clock): clock ticks per fragment
    // invocation, 0 where not clocked. Trust it only where the run's
    // validation (shader_clock in its context) says so.
    double clock_ticks_per_fragment = 0;

    // Of its variant's GLSL compiled offline, as `list --json` gives it;
    // absent where the tools are not installed.
    std::optional<ProgramMix> instruction_mix;

    AcrossRuns across;

    bool reused = false;  // taken from an earlier run (--resume or the results cache)
    std::string measured_at;
    bool operator==(const CaseResult&) const = default;
};

}  // namespace litbench
