// A broken OBJ is refused with its file and line, before tinyobjloader would
// fill in zeros or skip a face; the loader's own warnings are errors too.
#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/mesh.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;
using namespace litbench;

namespace {

std::string obj_error(const std::string& text) {
    try {
        (void)parse_obj(text, "model.obj");
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted:\n" + text;
}

const std::string triangle = "v 0 0 0\nv 1 0 0\nv 0 1 0\n";

}  // namespace

TEST(ObjInput, AGoodFileStillLoads) {
    const Mesh mesh = parse_obj(triangle + "vn 0 0 1\nf 1//1 2//1 3//1\n", "model.obj");
    EXPECT_EQ(mesh.triangle_count(), 1u);
    const Mesh quad = parse_obj(triangle + "v 1 1 0\nf 1 2 4 3\n", "model.obj");
    EXPECT_EQ(quad.triangle_count(), 2u);
    EXPECT_EQ(parse_obj(triangle + "v +1 1 0 1\nf -4 -3 -1\n", "model.obj").triangle_count(), 1u) << "w and a '+' sign are valid OBJ";
}

TEST(ObjInput, TheIssuesExampleNamesBothLines) {
    EXPECT_EQ(obj_error("v 1 2\nf 1 2 9\n"), "model.obj:1: a vertex needs 3 to 7 numbers, this line has 2");
    EXPECT_EQ(obj_error("v 1 2 3\nf 1 2 9\n"), "model.obj:2: face refers to vertex 2, but only 1 is defined above");
}

TEST(ObjInput, EachMalformedLineIsRefusedWithItsLine) {
    const std::vector<std::pair<std::string, std::string>> cases = {
        {triangle + "f 1 2 4\n", "model.obj:4: face refers to vertex 4, but only 3 are defined above"},
        {triangle + "f 1 2 -4\n", "model.obj:4: face refers to vertex -4"},
        {triangle + "f 1 2\n", "model.obj:4: a face needs at least 3 vertices, this one has 2"},
        {triangle + "f 1 2 0\n", "model.obj:4: face vertex index '0' is not a non-zero integer"},
        {triangle + "f 1 2 x\n", "model.obj:4: face vertex index 'x'"},
        {"v 0 nan 0\n", "model.obj:1: vertex coordinate 'nan' is not a finite number"},
        {"v 0 1e999 0\n", "model.obj:1: vertex coordinate '1e999'"},
        {"# header\n\nv 0 0 inf\n", "model.obj:3: vertex coordinate 'inf'"},
        {triangle + "vn 0 0 0\n", "model.obj:4: a normal has zero length"},
        {triangle + "vn 0 0 1\nf 1//1 2//1 3//2\n", "model.obj:5: face refers to normal 2, but only 1 is"},
        {triangle + "f 1/1 2/1 3/1\n", "model.obj:4: face refers to texture coordinate 1, but none is"},
    };
    for (const auto& [text, message] : cases) EXPECT_EQ(obj_error(text).rfind(message, 0), 0u) << obj_error(text);
}

// Found by fuzzing: "v\f0 2 0" is no vertex to tinyobjloader (only space and
// tab separate), so counting it let "f -3 -2 -1" index before the array.
TEST(ObjInput, LinesAndWordsAreSplitAsTinyobjloaderSplitsThem) {
    EXPECT_EQ(obj_error("v 0 0 0\rv 1 0 0\r\nv\f0 2 0\nf -3 -2 -1\n"),
              "model.obj:4: face refers to vertex -3, but only 2 are defined above");
    EXPECT_EQ(parse_obj("v 0 0 0\rv 1 0 0\r\nv 0 1 0\rf 1 2 3\r", "model.obj").triangle_count(), 1u) << "old Mac line ends";
}

TEST(ObjInput, LoaderWarningsAreErrors) {
    // tinyobjloader skips a nameless group and says so only in a warning.
    EXPECT_NE(obj_error(triangle + "g \nf 1 2 3\n").find("model.obj: OBJ file refused: Empty group name"), std::string::npos)
        << obj_error(triangle + "g \nf 1 2 3\n");
}

// Exporters write materials into every OBJ; litbench takes materials from the
// scene, so their statements are ignored, and the mesh is the same without them.
TEST(ObjInput, MaterialStatementsAreIgnored) {
    const Mesh plain = parse_obj(triangle + "f 1 2 3\n", "model.obj");
    const Mesh exported = parse_obj("mtllib model.mtl\r\n" + triangle + "usemtl gold\nf 1 2 3\n", "model.obj");
    ASSERT_EQ(exported.vertices.size(), plain.vertices.size());
    EXPECT_EQ(exported.indices, plain.indices);
    for (std::size_t i = 0; i < plain.vertices.size(); ++i) EXPECT_EQ(exported.vertices[i].position, plain.vertices[i].position);
    EXPECT_EQ(obj_error("mtllib model.mtl\n" + triangle + "usemtl gold\nf 1 2 4\n"),
              "model.obj:6: face refers to vertex 4, but only 3 are defined above")
        << "lines are still counted from the top";
}

TEST(ObjInput, RenderRefusesABrokenObjWithExitTwo) {
    const auto folder = lt::temporary_folder("obj-render");
    std::ofstream(folder / "broken.obj") << "v 1 2\nf 1 2 9\n";
    std::ifstream in(lt::data().scenes() / "perfragment.toml");
    std::string scene{std::istreambuf_iterator<char>(in), {}};
    const std::string teapot = "shape = { kind = \"teapot\", grid = 14 }";
    scene.replace(scene.find(teapot), teapot.size(), "shape = { kind = \"obj\", file = \"broken.obj\" }");
    std::ofstream(folder / "scene.toml") << scene;
    const auto result = lt::run_litbench("render --scene " + (folder / "scene.toml").string() + " -o " + (folder / "out.png").string());
    EXPECT_EQ(result.exit_code, 2) << result.output;
    EXPECT_TRUE(std::regex_search(result.output, std::regex("broken\\.obj:1: a vertex needs 3 to 7 numbers"))) << result.output;
    EXPECT_FALSE(std::filesystem::exists(folder / "out.png"));
}
