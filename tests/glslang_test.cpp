#include <fmt/core.h>
#include <fstream>

#include <gtest/gtest.h>

#include "draw/light_upload.hpp"
#include "program/variant_program.hpp"
#include "spec/scene_features.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

// The permutations a sweep can produce: each variant on each of its scenes,
// at the ends of its light-count axis and at every value of its parameter axes.
std::vector<std::pair<std::string, ProgramCase>> permutations(const VariantSpec& v) {
    std::vector<std::pair<std::string, ProgramCase>> out;
    const int capacity = light_capacity(v, lt::context().info().limits);
    for (const std::string& scene_name : v.scenes) {
        const SceneSpec scene = lt::catalogue().scene(scene_name);
        std::vector<int> counts{static_cast<int>(scene_lights(scene, std::nullopt).size())};
        if (const auto axis = v.axes.find("lights"); axis != v.axes.end())
            counts = {std::stoi(axis->second.front()), std::min(capacity, std::stoi(axis->second.back()))};
        for (int count : counts) {
            ProgramCase c{.light_count = count, .max_lights = capacity, .params = {},
                          .features = feature_defines(scene_features(scene, scene_lights(scene, count)))};
            out.emplace_back(fmt::format("{}@{}/lights={}", v.id, scene_name, count), c);
            for (const auto& [param, values] : v.axes)
                if (v.params.contains(param))
                    for (const auto& value : values) {
                        ProgramCase p = c;
                        p.params[param] = std::stod(value);
                        out.emplace_back(fmt::format("{}@{}/{}={}", v.id, scene_name, param, value), p);
                    }
        }
    }
    return out;
}

}  // namespace

// Offline validation with the Khronos reference compiler, independent of the
// driver that runs the tests: a permutation llvmpipe accepts but the GLSL
// specification does not would fail on another vendor's compiler.
TEST(Glslang, EveryPermutationTheCatalogueCanProduceValidates) {
    if (lt::run_shell("command -v glslangValidator").exit_code != 0) GTEST_SKIP() << "glslang-tools not installed";
    const auto folder = lt::temporary_folder("glslang");
    int validated = 0;
    for (const VariantSpec& v : lt::catalogue().variants())
        for (const auto& [name, program_case] : permutations(v)) {
            const ProgramSources s = variant_sources(v, lt::data(), program_case);
            std::ofstream(folder / "p.vert") << s.vertex.text;
            std::ofstream(folder / "p.frag") << s.fragment.text;
            const auto result = lt::run_shell("glslangValidator -l " + (folder / "p.vert").string() + " " + (folder / "p.frag").string());
            EXPECT_EQ(result.exit_code, 0) << name << ":\n" << result.output;
            ++validated;
        }
    EXPECT_GT(validated, static_cast<int>(lt::catalogue().variants().size()));
    // And the validator does reject: a permutation with an undefined symbol.
    std::ofstream(folder / "bad.frag") << "#version 430 core\nout vec4 c;\nvoid main() { c = vec4(undefined_value); }\n";
    EXPECT_NE(lt::run_shell("glslangValidator " + (folder / "bad.frag").string()).exit_code, 0);
}
