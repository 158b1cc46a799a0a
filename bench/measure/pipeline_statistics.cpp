#include "measure/pipeline_statistics.hpp"

#include <array>

#include "gl/objects.hpp"

namespace litbench {

namespace {

// Each mesh once: the extra copies a CPU-bound group draws would count
// only the fragments that pass GL_LEQUAL against the first copy's depth.
void draw_counted_frame(CaseRenderer& renderer) {
    const int draws = renderer.draws_per_frame();
    renderer.set_draws_per_frame(1);
    renderer.draw_batch(1);
    renderer.set_draws_per_frame(draws);
}

}  // namespace

std::optional<PipelineCounts> count_pipeline(GlContext& context, CaseRenderer& renderer) {
    if (!context.info().has_extension_arb_pipeline_statistics_query) {
        draw_counted_frame(renderer);
        return std::nullopt;
    }
    // Different query targets may be active together: one frame fills all four.
    constexpr std::array<GLenum, 4> targets{GL_VERTEX_SHADER_INVOCATIONS_ARB, GL_FRAGMENT_SHADER_INVOCATIONS_ARB,
                                            GL_CLIPPING_INPUT_PRIMITIVES_ARB, GL_CLIPPING_OUTPUT_PRIMITIVES_ARB};
    std::array<GlQuery, 4> queries;
    for (GlQuery& q : queries) q = generate<GlQuery>(glGenQueries);
    for (std::size_t i = 0; i < targets.size(); ++i) glBeginQuery(targets[i], queries[i].id());
    draw_counted_frame(renderer);
    for (const GLenum target : targets) glEndQuery(target);
    std::array<GLuint64, 4> values{};
    for (std::size_t i = 0; i < queries.size(); ++i) glGetQueryObjectui64v(queries[i].id(), GL_QUERY_RESULT, &values[i]);
    context.throw_pending_errors("counting pipeline statistics");
    return PipelineCounts{values[0], values[1], values[2], values[3]};
}

}  // namespace litbench
