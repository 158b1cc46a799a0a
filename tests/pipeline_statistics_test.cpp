#include <gtest/gtest.h>

#include "draw/gpu_mesh.hpp"
#include "draw/uniforms.hpp"
#include "measure/pipeline_statistics.hpp"
#include "program/program.hpp"
#include "reference/gbuffer.hpp"
#include "run/cost_counters.hpp"
#include "target/render_target.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

constexpr int width = 160, height = 120;

// Every fragment the rasteriser makes, with the depth test off: an occlusion
// query, counted per sample by every driver, so independent of the pipeline
// statistics under test. Equal to the covered pixels exactly when no two
// triangles share a pixel.
std::uint64_t rasterised_fragments(const PreparedCase& prepared) {
    const ShaderProgram program({assemble_source(lt::data().shaders(), "perfragment.vert", {{"unit_normal", "unit_normal/safe.glsl"}}, {}),
                                 assemble_source(lt::data().shaders(), "gbuffer.frag", {}, {})});
    const RenderTarget target(width, height, 2);
    target.bind();
    glDisable(GL_DEPTH_TEST);
    glUseProgram(program.id());
    const GlQuery query = generate<GlQuery>(glGenQueries);
    glBeginQuery(GL_SAMPLES_PASSED, query.id());
    for (const PlacedMesh& m : prepared.scene.meshes) {
        const GpuMesh mesh(m.mesh);
        set_mesh_uniforms(program, m);
        mesh.draw();
    }
    glEndQuery(GL_SAMPLES_PASSED);
    GLuint64 samples = 0;
    glGetQueryObjectui64v(query.id(), GL_QUERY_RESULT, &samples);
    glEnable(GL_DEPTH_TEST);
    return samples;
}

struct Counted {
    std::uint64_t fragment_invocations = 0, covered = 0, rasterised = 0;
};

Counted counted(const std::string& scene) {
    const PreparedCase prepared =
        prepare_case(lt::catalogue(), lt::data(), lt::context().info().limits, {.scene = scene, .width = width, .height = height});
    CaseRenderer renderer(lt::context(), prepared);
    const auto counts = count_pipeline(lt::context(), renderer);
    if (!counts) return {};
    return {counts->fragment_invocations, render_gbuffer(lt::context(), prepared.scene, lt::data()).covered_pixels(),
            rasterised_fragments(prepared)};
}

// llvmpipe counts 16 invocations per 4x4 block it shades, partly covered or
// not (Mesa's lp_rast.c: "not very accurate would need a popcount on the
// mask"), so there the count is exact only in blocks: docs/driver-behaviour.md.
bool counts_per_block() { return lt::context().info().renderer.find("llvmpipe") != std::string::npos; }

// Elsewhere the specification (ARB_pipeline_statistics_query) leaves it to
// the implementation whether helper invocations, and fragments a late depth
// test discards, are counted: so at least one invocation per fragment, and
// at most a 2x2 quad's four.
void expect_within_helper_quads(std::uint64_t invocations, std::uint64_t fragments, const std::string& scene) {
    EXPECT_GE(invocations, fragments) << scene;
    EXPECT_LE(invocations, 4 * fragments) << scene;
}

void expect_single_layer_counts(const Counted& c, const std::string& scene) {
    if (counts_per_block()) {
        EXPECT_EQ(c.fragment_invocations % 16, 0u) << scene;
        EXPECT_GE(c.fragment_invocations, c.covered) << scene;
    } else {
        expect_within_helper_quads(c.fragment_invocations, c.covered, scene);
    }
}

}  // namespace

TEST(PipelineStatistics, EveryShippedSceneShadesEachCoveredPixelAndNoMoreThanItRasterisesWhereItIsOneLayer) {
    if (!lt::context().info().has_extension_arb_pipeline_statistics_query) GTEST_SKIP() << "no GL_ARB_pipeline_statistics_query";
    int single_layer = 0;
    for (const SceneSpec& s : lt::catalogue().scenes()) {
        const Counted c = counted(s.name);
        ASSERT_GT(c.covered, 0u) << s.name;
        EXPECT_GE(c.rasterised, c.covered) << s.name;
        EXPECT_GE(c.fragment_invocations, c.covered) << s.name << ": every covered pixel is shaded at least once";
        if (c.rasterised == c.covered) {
            ++single_layer;
            expect_single_layer_counts(c, s.name);
        }
    }
    RecordProperty("single_layer_shipped_scenes", single_layer);
}

TEST(PipelineStatistics, OneLayerShadesItsCoveredPixels) {
    if (!lt::context().info().has_extension_arb_pipeline_statistics_query) GTEST_SKIP() << "no GL_ARB_pipeline_statistics_query";
    const Counted c = counted((std::filesystem::path(LITBENCH_TEST_DATA) / "one-layer.toml").string());
    ASSERT_GT(c.covered, 1000u);
    ASSERT_EQ(c.rasterised, c.covered) << "the test scene is not one layer";
    expect_single_layer_counts(c, "one-layer.toml");
}

TEST(PipelineStatistics, OverlappingMeshesDrawnBackToFrontShadeEveryRasterisedFragment) {
    if (!lt::context().info().has_extension_arb_pipeline_statistics_query) GTEST_SKIP() << "no GL_ARB_pipeline_statistics_query";
    const Counted c = counted((std::filesystem::path(LITBENCH_TEST_DATA) / "overlap.toml").string());
    ASSERT_GT(c.rasterised, c.covered + c.covered / 4) << "the test scene does not overlap enough";
    // Drawn back to front, no fragment fails the depth test: each is shaded.
    EXPECT_GE(c.fragment_invocations, c.rasterised);
    if (!counts_per_block()) expect_within_helper_quads(c.fragment_invocations, c.rasterised, "overlap.toml");
    EXPECT_GT(c.fragment_invocations, c.covered) << "overdraw must show";
}

TEST(PipelineStatistics, DerivedCostsDivideTheMeasuredTimeByTheCounts) {
    const GBuffer g{2, 1, {0, 0, 0, 0, 0, 0, 0, -1}, {}};  // one pixel covered, one background
    CaseResult r;
    r.median_ns = 1e6, r.lights = 8;
    r.counts = FrameCounts{.fragment_invocations = 4, .covered_pixels = g.covered_pixels(), .light_fragments = 32};
    ASSERT_EQ(r.counts->covered_pixels, 1u);
    derive_invocation_costs(r);
    EXPECT_DOUBLE_EQ(r.counts->ns_per_fragment, 250000);
    EXPECT_DOUBLE_EQ(r.counts->ns_per_fragment_light, 31250);
    EXPECT_DOUBLE_EQ(r.counts->overdraw, 4);
    r.lights = 0, r.counts->light_fragments = 0, r.counts->covered_pixels = 0;
    derive_invocation_costs(r);
    EXPECT_EQ(r.counts->ns_per_fragment_light, 0);
    EXPECT_EQ(r.counts->overdraw, 0);
    r.counts.reset();
    derive_invocation_costs(r);
    EXPECT_FALSE(r.counts) << "nothing counted, nothing derived";
}

// Each draw counted apart: the draws sum to the frame, and where lights are
// culled per draw the frame shades fewer light-fragments than fragments times
// the lights drawn (the cost model's per-light regressor), elsewhere exactly as many.
TEST(PipelineStatistics, DrawsCountedApartSumToTheFrameAndCulledDrawsShadeFewerLights) {
    const auto light_fragments_of = [](const std::string& variant) {
        const PreparedCase prepared = prepare_case(lt::catalogue(), lt::data(), lt::context().info().limits,
                                                   {.variant = variant, .width = width, .height = height, .light_count = 64});
        CaseRenderer renderer(lt::context(), prepared);
        const auto counts = count_pipeline(lt::context(), renderer);
        EXPECT_TRUE(counts.has_value());
        if (!counts) return std::pair<std::uint64_t, std::uint64_t>{};
        EXPECT_EQ(counts->fragment_invocations_per_draw.size(), prepared.scene.meshes.size());
        std::uint64_t sum = 0;
        for (const std::uint64_t f : counts->fragment_invocations_per_draw) sum += f;
        EXPECT_EQ(sum, counts->fragment_invocations);
        EXPECT_GT(counts->fragment_invocations, 0u);
        return std::pair{counts->light_fragments(renderer.lights_per_draw()), counts->fragment_invocations * 64};
    };
    const auto [culled, culled_drawn] = light_fragments_of("multilight/ssbo-culled");
    EXPECT_GT(culled, 0u);
    EXPECT_LT(culled, culled_drawn);
    const auto [ranged, ranged_drawn] = light_fragments_of("multilight/ssbo-windowed-culled");
    EXPECT_LT(ranged, ranged_drawn / 2) << "lights whose range ends short of a sphere: each is reached by few of the 64";
    const auto [unculled, unculled_drawn] = light_fragments_of("multilight/ssbo-attenuated");
    EXPECT_EQ(unculled, unculled_drawn);
}
