#include "measure/cost_counters.hpp"

#include <chrono>

#include "draw/shader_clock.hpp"
#include "draw/variant_mix.hpp"

namespace litbench {
namespace {

template <class Work>
void timed(double& seconds, Work work) {
    const auto start = std::chrono::steady_clock::now();
    work();
    seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace

CostCounters::CostCounters(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, bool shader_clock)
    : context_(&context), catalogue_(&catalogue), paths_(&paths), shader_clock_(shader_clock), mixes_(OfflineTools::found_at_build()) {}

void CostCounters::count(CaseRenderer& renderer, const GBuffer& coverage, CaseResult& r, CountingSeconds& seconds) {
    timed(seconds.pipeline_s, [&] { record_pipeline_counts(*context_, renderer, coverage, r); });
    timed(seconds.static_mix_s, [&] {
        const VariantSpec& variant = *renderer.prepared().variant;
        auto it = variant_mixes_.find(variant.id);
        if (it == variant_mixes_.end()) it = variant_mixes_.emplace(variant.id, variant_mix(mixes_, *catalogue_, *paths_, variant)).first;
        r.instruction_mix = it->second;
    });
    if (shader_clock_)
        timed(seconds.clock_s, [&] { r.clock_ticks_per_fragment = clocked_ticks_per_fragment(*context_, renderer.prepared()).value_or(0); });
}

}  // namespace litbench
