#pragma once
// How much work one frame of a case gave each pipeline stage
// (GL_ARB_pipeline_statistics_query, core in GL 4.6): the counts that say
// whether a variant is slower because it shades more fragments or because
// each fragment costs more. Counted in a frame of its own, never inside a
// measured batch, so the queries cannot change what is timed.
#include <cstdint>
#include <optional>

#include "draw/render_case.hpp"
#include "reference/gbuffer.hpp"
#include "results/run_results.hpp"

namespace litbench {

struct PipelineCounts {
    std::uint64_t vertex_invocations = 0, fragment_invocations = 0;
    std::uint64_t clipping_input_primitives = 0, clipping_output_primitives = 0;
};

// Draws one frame of `renderer`, each mesh once (also where the context has
// no pipeline statistics queries: its image is the case's), and counts it;
// nullopt where the context cannot count.
std::optional<PipelineCounts> count_pipeline(GlContext& context, CaseRenderer& renderer);

// The counting phase of a measured case, its frame left in the target: its
// counts, the G-buffer's coverage and what they make of its measured time
// (median_ns, per scene draw). Leaves `result` as it is where the driver
// cannot count.
void record_pipeline_counts(GlContext& context, CaseRenderer& renderer, const GBuffer& coverage, CaseResult& result);
// From the counts and median_ns: ns per fragment invocation, per fragment
// and light, and overdraw; 0 for each whose divisor is 0.
void derive_invocation_costs(CaseResult& result);

}  // namespace litbench
