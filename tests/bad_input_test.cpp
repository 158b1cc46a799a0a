#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace fs = std::filesystem;
namespace lt = litbench::testing;

namespace {

// A copy of a shipped scene with one text substitution.
fs::path scene_with(const fs::path& folder, const std::string& from, const std::string& to) {
    std::string text = lt::read_text(lt::data().scenes() / "perfragment.toml");
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    const fs::path file = folder / "scene.toml";
    std::ofstream(file) << text;
    return file;
}

struct Expectation {
    std::string arguments;
    std::string message_regex;
};

// Exit code 2, the message, and nothing left in the output folder.
void expect_input_error(const fs::path& folder, const Expectation& e) {
    const auto result = lt::run_litbench(e.arguments + " -o " + (folder / "out.png").string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_TRUE(std::regex_search(result.output, std::regex(e.message_regex))) << "wanted /" << e.message_regex
                                                                                << "/ in:\n" << result.output;
    for (const auto& entry : fs::directory_iterator(folder))
        EXPECT_NE(entry.path().extension(), ".png") << "partial output left: " << entry.path();
}

}  // namespace

TEST(BadInput, MissingSceneFile) {
    const auto folder = lt::temporary_folder("missing");
    expect_input_error(folder, {"render --scene " + (folder / "nope.toml").string(), "nope\\.toml: no such file"});
    expect_input_error(folder, {"render --scene nosuchscene", "unknown scene 'nosuchscene'; shipped scenes:.*perfragment"});
}

TEST(BadInput, MalformedToml) {
    const auto folder = lt::temporary_folder("malformed");
    const auto file = scene_with(folder, "fovy_deg = 60", "fovy_deg = = 60");
    expect_input_error(folder, {"render --scene " + file.string(), "scene\\.toml:9:\\d+: TOML syntax error"});
}

TEST(BadInput, UnknownKey) {
    const auto folder = lt::temporary_folder("unknown");
    const auto file = scene_with(folder, "fovy_deg = 60", "fovy = 60");
    expect_input_error(folder, {"render --scene " + file.string(), "scene\\.toml:9: unknown key 'camera\\.fovy'"});
}

TEST(BadInput, WrongType) {
    const auto folder = lt::temporary_folder("type");
    const auto file = scene_with(folder, "fovy_deg = 60", "fovy_deg = \"wide\"");
    expect_input_error(folder, {"render --scene " + file.string(),
                                "scene\\.toml:9: key 'camera\\.fovy_deg': expected a number, got a string"});
    const auto nested = scene_with(folder, "shininess = 100", "shininess = [1]");
    expect_input_error(folder, {"render --scene " + nested.string(),
                                "scene\\.toml:\\d+: key 'mesh\\[0\\]\\.material\\.shininess': expected a number, got an array"});
}

TEST(BadInput, NegativeOrMalformedSize) {
    const auto folder = lt::temporary_folder("size");
    expect_input_error(folder, {"render --scene perfragment --size=-5x10", "--size '-5x10'"});
    expect_input_error(folder, {"render --scene perfragment --size 800by600", "expected WIDTHxHEIGHT"});
}

TEST(BadInput, MeshThatFailsToLoad) {
    const auto folder = lt::temporary_folder("mesh");
    std::ofstream(folder / "broken.obj") << "v 0 0 0\n";
    const auto file = scene_with(folder, "shape = { kind = \"teapot\", grid = 14 }", "shape = { kind = \"obj\", file = \"broken.obj\" }");
    expect_input_error(folder, {"render --scene " + file.string(), "broken\\.obj: OBJ file has no faces"});
    const auto missing = scene_with(folder, "shape = { kind = \"teapot\", grid = 14 }", "shape = { kind = \"obj\", file = \"gone.obj\" }");
    expect_input_error(folder, {"render --scene " + missing.string(), "scene\\.toml:\\d+: key 'mesh\\[0\\]\\.shape\\.file': OBJ file '.*gone\\.obj' does not exist"});
    const auto shape = scene_with(folder, "kind = \"teapot\"", "kind = \"dodecahedron\"");
    expect_input_error(folder, {"render --scene " + shape.string(), "unknown shape 'dodecahedron'"});
}

TEST(BadInput, ShaderThatFailsToCompile) {
    // A data root of our own: the shipped tree plus one broken piece and a variant using it.
    const auto root = lt::temporary_folder("shader");
    fs::copy(lt::data().shaders(), root / "shaders", fs::copy_options::recursive);
    fs::copy(lt::data().variants(), root / "variants", fs::copy_options::recursive);
    std::ofstream(root / "shaders/specular/broken.glsl")
        << "// a typo on line 3\nfloat specular_term(vec3 s, vec3 n, vec3 v, float f) {\n    return pow(max(dot(s, n), 0.0), f)\n}\n";
    std::ofstream(root / "variants/specular/broken.toml")
        << "family = \"specular\"\nscenes = [\"perfragment\"]\nvertex = \"perfragment.vert\"\nfragment = \"perfragment.frag\"\n"
           "[slots]\nspecular = \"specular/broken.glsl\"\n";
    const auto out = lt::temporary_folder("shader-out");
    expect_input_error(out, {"--data " + root.string() + " render --variant specular/broken",
                             "fragment shader .* does not compile:\\n.*shaders/specular/broken\\.glsl:[34]: "});
}

TEST(BadInput, LightSpaceThatTheShadersDoNotUse) {
    // World-space lights handed to eye-space stages would draw a wrong but plausible picture.
    const auto variants = lt::temporary_folder("light-space");
    std::ofstream(variants / "world-lights-eye-stages.toml")
        << "family = \"space\"\nscenes = [\"perfragment\"]\nvertex = \"perfragment.vert\"\nfragment = \"perfragment.frag\"\n"
           "[lights]\nspace = \"world\"\n";
    const auto out = lt::temporary_folder("light-space-out");
    expect_input_error(out, {"--variants " + variants.string() + " render --variant world-lights-eye-stages",
                             "world-lights-eye-stages\\.toml: \\[lights\\] space = \"world\" but its shaders never read CameraPosition"});
}
