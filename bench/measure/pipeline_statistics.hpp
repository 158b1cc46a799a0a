#pragma once
// How much work one frame of a case gave each pipeline stage
// (GL_ARB_pipeline_statistics_query, core in GL 4.6): the counts that say
// whether a variant is slower because it shades more fragments or because
// each fragment costs more. Counted in a frame of its own, never inside a
// measured batch, so the queries cannot change what is timed.
#include <cstdint>
#include <optional>
#include <vector>

#include "draw/render_case.hpp"

namespace litbench {

struct PipelineCounts {
    std::uint64_t vertex_invocations = 0, fragment_invocations = 0;
    std::uint64_t clipping_input_primitives = 0, clipping_output_primitives = 0;
    // Per mesh draw, in the scene's order: they sum to fragment_invocations.
    std::vector<std::uint64_t> fragment_invocations_per_draw;
    // Fragment invocations times the lights each one's draw loops over, summed
    // over the draws: the per-light work of the frame, where lights culled per
    // draw make it less than fragments times the lights drawn.
    std::uint64_t light_fragments(const std::vector<std::size_t>& lights_per_draw) const;
};

// Draws one frame of `renderer`, each mesh once (also where the context has
// no pipeline statistics queries: its image is the case's), and counts it;
// nullopt where the context cannot count.
std::optional<PipelineCounts> count_pipeline(GlContext& context, CaseRenderer& renderer);

}  // namespace litbench
