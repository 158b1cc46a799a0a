#include "run/cost_counters.hpp"

#include <chrono>

#include "draw/shader_clock.hpp"
#include "draw/variant_mix.hpp"
#include "spec/axis.hpp"

namespace litbench {
namespace {

template <class Work>
void timed(double& seconds, Work work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

void record_pipeline_counts(GlContext& context, CaseRenderer& renderer, const GBuffer& coverage, CaseResult& r) {
    const std::optional<PipelineCounts> counts = count_pipeline(context, renderer);
    if (!counts || counts->fragment_invocations == 0) return;
    r.counts = FrameCounts{.vertex_invocations = counts->vertex_invocations, .fragment_invocations = counts->fragment_invocations,
                           .clipping_input_primitives = counts->clipping_input_primitives,
                           .clipping_output_primitives = counts->clipping_output_primitives,
                           .covered_pixels = coverage.covered_pixels(),
                           .light_fragments = counts->light_fragments(renderer.lights_per_draw())};
    r.lights = renderer.prepared().scene.lights.size();
    r.light_culling = renderer.prepared().variant->cull_lights;
    derive_invocation_costs(r);
}

void derive_invocation_costs(CaseResult& r) {
    if (!r.counts) return;
    FrameCounts& n = *r.counts;
    const auto fragments = static_cast<double>(n.fragment_invocations);
    n.ns_per_fragment = fragments > 0 ? r.median_ns / fragments : 0;
    n.ns_per_fragment_light = n.light_fragments > 0 ? r.median_ns / static_cast<double>(n.light_fragments) : 0;
    n.overdraw = n.covered_pixels > 0 ? fragments / static_cast<double>(n.covered_pixels) : 0;
}

CostCounters::CostCounters(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, bool shader_clock)
    : context_(&context), catalogue_(&catalogue), paths_(&paths), shader_clock_(shader_clock) {}

void CostCounters::count_mixes(const std::vector<const VariantSpec*>& variants, CountingSeconds& seconds) {
    timed(seconds.static_mix_s, [&] {
        for (const VariantSpec* v : variants)
            if (!variant_mixes_.contains(v->id)) variant_mixes_.emplace(v->id, variant_code(*v));
    });
}

CostCounters::VariantCode CostCounters::variant_code(const VariantSpec& v) {
    // Only a light sweep asks whether its counts share one code; other
    // variants' scenes need not take another light count.
    const bool sweeps_lights = v.axes.contains(name_of(builtin_axis_names, BuiltinAxis::lights));
    return {variant_mix(mixes_, *catalogue_, *paths_, v),
            sweeps_lights && light_count_in_code(mixes_, *catalogue_, *paths_, v)};
}

void CostCounters::count(CaseRenderer& renderer, const GBuffer& coverage, CaseResult& r, CountingSeconds& seconds) {
    timed(seconds.pipeline_s, [&] { record_pipeline_counts(*context_, renderer, coverage, r); });
    const VariantSpec& variant = *renderer.prepared().variant;
    count_mixes({&variant}, seconds);  // a no-op for the variants counted before measuring
    const VariantCode& code = variant_mixes_.at(variant.id);
    r.instruction_mix = code.mix;
    r.light_count_in_code = code.light_count_in_code;
    if (shader_clock_)
        timed(seconds.clock_s, [&] { r.clock_ticks_per_fragment = clocked_ticks_per_fragment(*context_, renderer.prepared()).value_or(0); });
}

}  // namespace litbench
