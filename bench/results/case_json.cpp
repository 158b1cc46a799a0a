#include "results/case_json.hpp"

namespace litbench {

using json_fields::derived_field;
using json_fields::Field;
using json_fields::field;
using json_fields::flat_record;
using json_fields::Fields;
using json_fields::named_field;
using json_fields::Presence;
using nlohmann::json;

Fields<InstructionMix> fields_of(std::type_identity<InstructionMix>) {
    Fields<InstructionMix> out;
    for (const MixField& f : instruction_mix_fields)
        // Schema version 1 counted SSBO loads among the uniform loads, and had no storage_loads.
        out.push_back(field(f.key, f.member, f.member == &InstructionMix::storage_loads ? Presence::since : Presence::required));
    return out;
}

Fields<ProgramMix> fields_of(std::type_identity<ProgramMix>) {
    return {field("vertex", &ProgramMix::vertex), field("fragment", &ProgramMix::fragment)};
}

Fields<AcrossRuns> fields_of(std::type_identity<AcrossRuns>) {
    return {field("runs", &AcrossRuns::runs), field("ratio", &AcrossRuns::ratio), field("low", &AcrossRuns::low),
            field("high", &AcrossRuns::high), field("in_machine_state", &AcrossRuns::in_machine_state)};
}

namespace {

// Google Benchmark's own keys, which its compare.py reads: derived from the
// fields below, never read back.
Fields<CaseResult> benchmark_schema_fields() {
    return {derived_field<CaseResult>("name", [](const CaseResult& c) { return json(c.id + "_median"); }),
            field("run_name", &CaseResult::id),
            derived_field<CaseResult>("run_type", [](const CaseResult&) { return json("aggregate"); }),
            derived_field<CaseResult>("aggregate_name", [](const CaseResult&) { return json("median"); }),
            derived_field<CaseResult>("repetitions", [](const CaseResult& c) { return json(c.samples_ns.size()); }),
            derived_field<CaseResult>("threads", [](const CaseResult&) { return json(1); }),
            derived_field<CaseResult>("iterations", [](const CaseResult& c) { return json(c.frames_per_sample); }),
            field("real_time", &CaseResult::median_ns),
            field("cpu_time", &CaseResult::cpu_time_ns),
            derived_field<CaseResult>("time_unit", [](const CaseResult&) { return json("ns"); }),
            derived_field<CaseResult>("gpu_time", [](const CaseResult& c) { return c.clock == TimerMode::wall ? json(nullptr) : json(c.median_ns); }),
            derived_field<CaseResult>("samples", [](const CaseResult& c) { return json(c.samples_ns.size()); })};
}

Fields<CaseResult> measured_fields() {
    using C = CaseResult;
    return {field("outliers", &C::outliers), field("cpu_iterations", &C::cpu_iterations), field("axes", &C::axes),
            field("noise_history", &C::noise_history), field("variant", &C::variant), field("family", &C::family),
            field("scene", &C::scene), field("group", &C::group), field("baseline", &C::baseline),
            field("measured_at", &C::measured_at), named_field("clock", &C::clock, timer_mode_names),
            named_field("stop_reason", &C::stop_reason, stop_reason_names), field("mean", &C::mean_ns), field("min", &C::min_ns),
            field("ci_low", &C::ci_low_ns), field("ci_high", &C::ci_high_ns), field("noise", &C::noise), field("drift", &C::drift),
            field("measuring_s", &C::measuring_s), field("warmup_s", &C::warmup_s), field("compile_s", &C::compile_s),
            field("cpu_wall_time", &C::cpu_wall_ns), field("submit_time", &C::submit_ns), field("ratio", &C::ratio),
            field("ratio_low", &C::ratio_low), field("ratio_high", &C::ratio_high),
            field("width", &C::width), field("height", &C::height), field("frames_per_sample", &C::frames_per_sample),
            field("warmup_batches", &C::warmup_batches), field("noisy", &C::noisy), field("pareto", &C::pareto),
            field("reused", &C::reused)};
}

// Since litbench measured in visits with an anchor; older files read as one
// visit without anchor or paired blocks. The log-scale spread since intervals
// are t intervals over visits; older files read as no spread known.
Fields<CaseResult> visit_fields() {
    using C = CaseResult;
    const auto since = Presence::since;
    return {field("visits", &C::visits, since), field("draws_per_frame", &C::draws_per_frame, since),
            field("source_hash", &C::source_hash, since), field("ratio_noise", &C::ratio_noise, since),
            field("ratio_log_se", &C::ratio_log_se, since),
            field("ratio_df", &C::ratio_df, since), field("ratio_blocks", &C::ratio_blocks, since),
            field("anchor_blocks", &C::anchor_blocks, since), field("sample_visits", &C::sample_visits, since),
            field("block_visits", &C::block_visits, since), field("aa_copy", &C::aa_copy, since),
            field("cpu_bound", &C::cpu_bound, since)};
}

// Written only where the driver counted; present where fragment_invocations
// is. Each key was added in its own version: older files keep 0.
Fields<FrameCounts> frame_count_fields() {
    using F = FrameCounts;
    const auto since = Presence::since;
    return {field("fragment_invocations", &F::fragment_invocations), field("vertex_invocations", &F::vertex_invocations, since),
            field("clipping_input_primitives", &F::clipping_input_primitives, since),
            field("clipping_output_primitives", &F::clipping_output_primitives, since),
            field("covered_pixels", &F::covered_pixels, since), field("light_fragments", &F::light_fragments, since),
            field("ns_per_fragment", &F::ns_per_fragment, since), field("ns_per_fragment_light", &F::ns_per_fragment_light, since),
            field("overdraw", &F::overdraw, since)};
}

// The case's lights and the costs measured beside the counts, written with them.
Fields<CaseResult> counted_fields() {
    using C = CaseResult;
    const auto since = Presence::since;
    Fields<C> out = {field("lights", &C::lights, since), field("clock_ticks_per_fragment", &C::clock_ticks_per_fragment, since),
                     named_field("light_culling", &C::light_culling, light_culling_names, since),
                     field("light_count_in_code", &C::light_count_in_code, since)};
    for (auto& f : out)
        f.write = [write = f.write](const C& c, json& j) {
            if (c.counts) write(c, j);
        };
    out.push_back(flat_record(&C::counts, frame_count_fields()));
    return out;
}

// Flat, as Google Benchmark's readers and older files have them; present
// where the first key is.
Fields<CaseResult> anchor_fields() {
    using A = AnchorRatio;
    const auto since = Presence::since;
    return {flat_record(&CaseResult::anchor, Fields<A>{field("anchor_ratio", &A::ratio), field("anchor_low", &A::low, since),
                                                       field("anchor_high", &A::high, since)})};
}

Fields<CaseResult> reference_fields() {
    using R = ReferenceScore;
    const auto since = Presence::since;
    return {flat_record(&CaseResult::reference, Fields<R>{field("ref_max_abs", &R::max_abs), field("ref_p99_abs", &R::p99_abs, since),
                                                          field("ref_mean_abs", &R::mean_abs, since), field("ref_psnr_db", &R::psnr_db, since)})};
}

Fields<CaseResult> all_case_fields() {
    Fields<CaseResult> out = benchmark_schema_fields();
    for (Fields<CaseResult> part : {measured_fields(), reference_fields(), visit_fields(), anchor_fields(), counted_fields()})
        out.insert(out.end(), part.begin(), part.end());
    out.push_back(field("instruction_mix", &CaseResult::instruction_mix));
    // Written where the history had at least 3 earlier runs of the case.
    out.push_back(field("across_runs", &CaseResult::across, Presence::since));
    Field<CaseResult>& across = out.back();
    across.write = [write = across.write](const CaseResult& c, json& j) {
        if (c.across.runs > 0) write(c, j);
    };
    return out;
}

}  // namespace

const Fields<CaseResult>& case_fields() {
    static const Fields<CaseResult> fields = all_case_fields();
    return fields;
}

json case_entry(const CaseResult& c) { return json_fields::write_fields(c, case_fields()); }

CaseResult case_from(const json& entry, const std::string& where) {
    CaseResult c;
    json_fields::read_fields(c, entry, case_fields(), where);
    // Before the score was optional, an unscored case wrote zeros, and a PSNR of 0 dB is no score a frame gets.
    if (c.reference && c.reference->psnr_db == 0) c.reference.reset();
    // Before draws were counted apart, every draw shaded every light drawn.
    if (c.counts && !entry.contains("light_fragments")) c.counts->light_fragments = c.counts->fragment_invocations * c.lights;
    return c;
}

Fields<Finding> fields_of(std::type_identity<Finding>) {
    using F = Finding;
    const auto since = Presence::since;
    return {
        field("family", &F::family), field("groups", &F::groups), field("where", &F::where), field("against", &F::against),
        field("recommended", &F::recommended), field("why", &F::why), field("shown_group", &F::shown_group),
        field("ratio", &F::ratio), field("ratio_low", &F::ratio_low), field("ratio_high", &F::ratio_high),
        // Since the pick among members was corrected for; before, every interval was 95%.
        field("confidence", &F::confidence, since), field("chosen_among", &F::chosen_among, since),
        field("ratio_min", &F::ratio_min), field("ratio_max", &F::ratio_max), field("verdict", &F::verdict),
        field("floor", &F::floor), field("scored", &F::scored), field("ref_p99_abs", &F::ref_p99_abs),
        field("ref_max_abs", &F::ref_max_abs), field("stress", &F::stress), field("stress_case", &F::stress_case),
        field("passed_over", &F::passed_over),
        // Since the history.
        field("across_runs", &F::across_runs, since), field("across_ratio", &F::across_ratio, since),
        field("across_low", &F::across_low, since), field("across_high", &F::across_high, since),
        field("in_machine_state", &F::in_machine_state, since),
        // Since findings said SAME, near the floor and what would settle UNSURE.
        field("same_as", &F::same_as, since), field("same_widest", &F::same_widest, since), field("same_ratio", &F::same_ratio, since),
        field("same_low", &F::same_low, since), field("same_high", &F::same_high, since),
        field("same_confidence", &F::same_confidence, since), field("differing", &F::differing, since),
        field("near_floor", &F::near_floor, since), field("settle_visits", &F::settle_visits, since),
        field("settle_s", &F::settle_s, since), field("settle_member", &F::settle_member, since), field("settle", &F::settle, since),
        field("settle_command", &F::settle_command, since)};
}

}  // namespace litbench
