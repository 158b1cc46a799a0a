// A case is measured against the device and the memory budget before any of
// it is allocated: the estimate is the generators' own counts, and what it
// refuses it refuses with the need against the limit.
#include <algorithm>
#include <fstream>

#include <fmt/core.h>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "draw/case_budget.hpp"
#include "draw/render_case.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
namespace lt = litbench::testing;
using namespace litbench;

namespace {

fs::path scene_with(const std::string& name, const std::string& from, const std::string& to) {
    std::string text = lt::read_text(lt::data().scenes() / (name + ".toml"));
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const fs::path file = lt::temporary_folder("budget") / (name + ".toml");
    std::ofstream(file) << text;
    return file;
}

std::string refusal(const SceneSpec& spec, const SceneOptions& options, const GlLimits& limits) {
    try {
        require_within_budget(spec, options, limits);
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted";
}

}  // namespace

TEST(CaseBudget, EstimateIsWhatTheGeneratorsBuild) {
    for (const SceneSpec& spec : lt::catalogue().scenes())
        for (const std::optional<int> tessellation : {std::optional<int>(), std::optional<int>(7)}) {
            if (std::ranges::any_of(spec.meshes, [](const MeshSpec& m) { return m.shape.kind == ShapeKind::obj; })) continue;
            const SceneOptions options{.width = 32, .height = 24, .light_count = 5, .tessellation = tessellation};
            const Scene scene = build_scene(spec, options);
            const SceneCost cost = estimate_scene_cost(spec, options);
            double vertices = 0, indices = 0;
            for (const PlacedMesh& m : scene.meshes) {
                vertices += static_cast<double>(m.mesh.vertices.size());
                indices += static_cast<double>(m.mesh.indices.size());
            }
            EXPECT_EQ(cost.vertices, vertices) << spec.name;
            EXPECT_EQ(cost.indices, indices) << spec.name;
            EXPECT_EQ(cost.lights, static_cast<double>(scene.lights.size())) << spec.name;
            EXPECT_EQ(cost.pixels, 32.0 * 24.0);
        }
}

TEST(CaseBudget, AHundredMillionSlicesIsRefusedBeforeAllocating) {
    const SceneSpec spec = load_scene(scene_with("spot", "kind = \"plane\"", "kind = \"sphere\", slices = 100000000, stacks = 20 } #"));
    // Were it built first, this test would run for minutes and take tens of GB.
    const std::string why = refusal(spec, {.width = 64, .height = 48}, lt::context().info().limits);
    EXPECT_NE(why.find("scene 'spot': a mesh needs 2.1e+09 vertices and 3.8e+09 triangles; one draw takes at most"), std::string::npos)
        << why;
}

TEST(CaseBudget, MemoryBudgetSaysWhatTheSceneNeeds) {
    const SceneSpec spec = load_scene(scene_with("spot", "kind = \"plane\"", "kind = \"sphere\", slices = 100000, stacks = 2000 } #"));
    GlLimits limits = lt::context().info().limits;
    limits.memory_budget_bytes = 1u << 30;
    const std::string why = refusal(spec, {.width = 64, .height = 48}, limits);
    EXPECT_NE(why.find("scene 'spot' needs about "), std::string::npos) << why;
    EXPECT_NE(why.find("2e+08 vertices and 4e+08 triangles"), std::string::npos) << why;
    EXPECT_NE(why.find("over the memory budget of 1.0 GiB (--max-memory)"), std::string::npos) << why;
    limits.memory_budget_bytes = 0;
    EXPECT_EQ(refusal(spec, {.width = 64, .height = 48}, limits), "accepted") << "0 is unbounded";
}

TEST(CaseBudget, LightsAndImagesCountToo) {
    const SceneSpec& multilight = lt::catalogue().scene("multilight");
    GlLimits limits = lt::context().info().limits;
    limits.memory_budget_bytes = 64u << 20;
    EXPECT_EQ(refusal(multilight, {.width = 64, .height = 48, .light_count = 8}, limits), "accepted");
    EXPECT_NE(refusal(multilight, {.width = 64, .height = 48, .light_count = 2000000000}, limits).find("2e+09 lights"),
              std::string::npos);
    EXPECT_NE(refusal(multilight, {.width = 4000, .height = 4000}, limits).find("4000x4000 images"), std::string::npos);
    limits.memory_budget_bytes = 0;
    const int largest = std::min(limits.max_texture_size, limits.max_renderbuffer_size);
    ASSERT_GT(largest, 0);
    EXPECT_NE(refusal(multilight, {.width = largest + 1, .height = 8}, limits)
                  .find(fmt::format("the device's render targets are at most {}x{}", largest, largest)),
              std::string::npos);
}

TEST(CaseBudget, RenderRefusesWithExitTwoAndMaxMemory) {
    const auto folder = lt::temporary_folder("budget-cli");
    const auto file = scene_with("spot", "kind = \"plane\"", "kind = \"sphere\", slices = 100000000, stacks = 20 } #");
    auto result = lt::run_litbench("render --scene " + file.string() + " --size 64x48 -o " + (folder / "a.png").string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("a mesh needs 2.1e+09 vertices"), std::string::npos) << result.output;
    result = lt::run_litbench("--max-memory 1K render --scene spot --size 64x48 -o " + (folder / "b.png").string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("over the memory budget of 1.0 KiB"), std::string::npos) << result.output;
    result = lt::run_litbench("--max-memory lots render --scene spot -o " + (folder / "c.png").string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_NE(result.output.find("--max-memory: 'lots' is not a size such as 4G"), std::string::npos) << result.output;
    EXPECT_TRUE(fs::is_empty(folder));
}

TEST(CaseBudget, DefaultBudgetIsHalfTheMachineAndAtMostTheGpu) {
    const std::uint64_t half = default_memory_budget(0);
    EXPECT_GT(half, 0u);
    EXPECT_EQ(default_memory_budget(half / 4), half / 4) << "a GPU smaller than half the host binds";
    EXPECT_EQ(default_memory_budget(half * 4), half);
    EXPECT_LE(lt::context().info().limits.memory_budget_bytes, half);
}
