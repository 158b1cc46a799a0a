#include "measure/pipeline_statistics.hpp"

#include <array>
#include <cassert>

#include "gl/objects.hpp"

namespace litbench {

namespace {

// Each mesh once: the extra copies a CPU-bound group draws would count
// only the fragments that pass GL_LEQUAL against the first copy's depth.
void draw_counted_frame(CaseRenderer& renderer, const SceneRenderer::DrawWrapper& around_draw = {}) {
    const int draws = renderer.draws_per_frame();
    renderer.set_draws_per_frame(1);
    renderer.draw_wrapped(around_draw);
    renderer.set_draws_per_frame(draws);
}

GLuint64 result_of(const GlQuery& query) {
    GLuint64 value = 0;
    glGetQueryObjectui64v(query.id(), GL_QUERY_RESULT, &value);
    return value;
}

}  // namespace

std::optional<PipelineCounts> count_pipeline(GlContext& context, CaseRenderer& renderer) {
    if (!context.info().has_extension_arb_pipeline_statistics_query) {
        draw_counted_frame(renderer);
        return std::nullopt;
    }
    // Different query targets may be active together: one frame fills the
    // three frame-wide counts, while one fragment query at a time counts each draw.
    constexpr std::array<GLenum, 3> targets{GL_VERTEX_SHADER_INVOCATIONS_ARB, GL_CLIPPING_INPUT_PRIMITIVES_ARB,
                                            GL_CLIPPING_OUTPUT_PRIMITIVES_ARB};
    std::array<GlQuery, 3> queries;
    for (GlQuery& q : queries) q = generate<GlQuery>(glGenQueries);
    std::vector<GlQuery> per_draw;
    for (std::size_t i = 0; i < targets.size(); ++i) glBeginQuery(targets[i], queries[i].id());
    draw_counted_frame(renderer, [&](std::size_t, const std::function<void()>& draw) {
        per_draw.push_back(generate<GlQuery>(glGenQueries));
        glBeginQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB, per_draw.back().id());
        draw();
        glEndQuery(GL_FRAGMENT_SHADER_INVOCATIONS_ARB);
    });
    for (const GLenum target : targets) glEndQuery(target);
    PipelineCounts counts{result_of(queries[0]), 0, result_of(queries[1]), result_of(queries[2]), {}};
    for (const GlQuery& q : per_draw) counts.fragment_invocations_per_draw.push_back(result_of(q));
    for (const std::uint64_t f : counts.fragment_invocations_per_draw) counts.fragment_invocations += f;
    context.throw_pending_errors("counting pipeline statistics");
    return counts;
}

std::uint64_t PipelineCounts::light_fragments(const std::vector<std::size_t>& lights_per_draw) const {
    assert(lights_per_draw.size() == fragment_invocations_per_draw.size());  // one of each per mesh
    std::uint64_t sum = 0;
    for (std::size_t i = 0; i < fragment_invocations_per_draw.size(); ++i) sum += fragment_invocations_per_draw[i] * lights_per_draw[i];
    return sum;
}

}  // namespace litbench
