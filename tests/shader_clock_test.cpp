#include <gtest/gtest.h>

#include "draw/shader_clock.hpp"
#include "results/cost_model.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

PreparedCase prepared(const std::string& variant) {
    return prepare_case(lt::catalogue(), lt::data(), lt::context().info().limits, {.variant = variant, .width = 96, .height = 72});
}

// Two variants' light sweeps, each time exact and each clocked at `rate`
// ticks per ns of per-light work plus a constant.
std::vector<CaseResult> clocked_sweeps(double rate_a, double rate_b) {
    std::vector<CaseResult> cases;
    for (const auto& [variant, per_light, rate] : {std::tuple{std::string("f/a"), 3.0, rate_a}, {std::string("f/b"), 5.0, rate_b}})
        for (const int lights : {1, 2, 4, 8, 16}) {
            CaseResult c;
            c.id = variant + "@s/lights=" + std::to_string(lights);
            const std::string family = "f", scene = "s";  // copies, not literals: GCC 12's -Wrestrict misfires on those
            c.variant = variant, c.family = family, c.scene = scene;
            c.lights = static_cast<std::uint64_t>(lights);
            c.counts = FrameCounts{.fragment_invocations = 1000, .light_fragments = 1000 * c.lights};
            c.median_ns = 1e5 + per_light * 1000 * lights * (1 + 0.001 * (lights % 3));
            c.ci_low_ns = c.median_ns * 0.99, c.ci_high_ns = c.median_ns * 1.01;
            c.clock_ticks_per_fragment = 40 + rate * per_light * lights;
            cases.push_back(c);
        }
    return cases;
}

}  // namespace

TEST(ShaderClock, TheInstrumentedBuildEnablesTheClockAndChangesNothingElse) {
    const PreparedCase p = prepared("point/plain");
    const ProgramSources clocked = clock_instrumented(p.sources);
    EXPECT_EQ(clocked.vertex.text, p.sources.vertex.text);
    const std::string& text = clocked.fragment.text;
    EXPECT_EQ(text.substr(0, text.find('\n')), p.sources.fragment.text.substr(0, p.sources.fragment.text.find('\n')));
    EXPECT_NE(text.find("\n#extension GL_ARB_shader_clock : require\n#define LITBENCH_SHADER_CLOCK 1\n"), std::string::npos);
    EXPECT_EQ(text.size(), p.sources.fragment.text.size() + std::string("#extension GL_ARB_shader_clock : require\n#define LITBENCH_SHADER_CLOCK 1\n").size());
}

TEST(ShaderClock, ClocksPerFragmentLightingAndNotPerVertexLighting) {
    if (!lt::context().info().has_extension_arb_shader_clock) GTEST_SKIP() << "no GL_ARB_shader_clock";
    const auto ticks = clocked_ticks_per_fragment(lt::context(), prepared("point/plain"));
    ASSERT_TRUE(ticks);
    EXPECT_GT(*ticks, 0);
    EXPECT_FALSE(clocked_ticks_per_fragment(lt::context(), prepared("interpolation/gouraud"))) << "Gouraud lights per vertex";
}

TEST(ShaderClock, IsTrustedOnlyWhereItsRateAgreesAcrossSweeps) {
    const auto agreeing = clocked_sweeps(2.0, 2.1);
    const ShaderClockCheck ok = validate_shader_clock(fit_cost_models(agreeing), agreeing);
    EXPECT_EQ(ok.sweeps, 2);
    EXPECT_TRUE(ok.trusted) << ok.reason;
    EXPECT_NEAR(ok.ticks_per_ns_low, 2.0, 0.05);
    const auto disagreeing = clocked_sweeps(2.0, 3.0);
    const ShaderClockCheck bad = validate_shader_clock(fit_cost_models(disagreeing), disagreeing);
    EXPECT_FALSE(bad.trusted);
    EXPECT_NE(bad.reason.find("differs"), std::string::npos) << bad.reason;
    std::vector<CaseResult> unclocked = agreeing;
    for (CaseResult& c : unclocked) c.clock_ticks_per_fragment = 0;
    EXPECT_EQ(validate_shader_clock(fit_cost_models(unclocked), unclocked).sweeps, 0);
}
