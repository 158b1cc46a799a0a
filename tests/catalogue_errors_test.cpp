#include <fstream>
#include <regex>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace fs = std::filesystem;
namespace lt = litbench::testing;

namespace {

// A folder holding one variant file with the given body; returns litbench's answer to `list`.
lt::CommandResult list_with(const std::string& name, const std::string& body) {
    const auto folder = lt::temporary_folder("variant-" + name);
    std::ofstream(folder / (name + ".toml")) << body;
    return lt::run_litbench("--variants " + folder.string() + " list");
}

const std::string header = "family = \"x\"\nscenes = [\"perfragment\"]\nvertex = \"perfragment.vert\"\nfragment = \"perfragment.frag\"\n";

void expect_error(const lt::CommandResult& r, const std::string& pattern) {
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(pattern))) << "wanted /" << pattern << "/ in:\n" << r.output;
}

}  // namespace

TEST(CatalogueErrors, UnknownFamilyAndVariant) {
    expect_error(lt::run_litbench("list --family nosuch"), "unknown family 'nosuch'; families: directional");
    expect_error(lt::run_litbench("render --variant spot/nosuch -o /tmp/litbench-never.png"),
                 "unknown variant 'spot/nosuch'");
}

TEST(CatalogueErrors, UnknownAxis) {
    expect_error(list_with("axis", header + "[axes]\nlightz = [1, 2]\n"), "axis\\.toml:6: key 'axes\\.lightz': unknown axis 'lightz'");
}

TEST(CatalogueErrors, AxisValueOutOfRange) {
    expect_error(list_with("range", header + "[axes]\nlights = [1, -2]\n"), "range\\.toml:6: key 'axes\\.lights': lights values must be integers");
    expect_error(list_with("param", header + "[params]\nlevels = { value = 4, min = 1, max = 8 }\n[axes]\nlevels = [2, 9]\n"),
                 "param\\.toml:8: key 'axes\\.levels': levels must be within \\[1, 8\\], got 9");
}

TEST(CatalogueErrors, RelationToAMissingVariant) {
    expect_error(list_with("rel", header + "[[relation]]\nkind = \"identical\"\nwith = [\"spot/gone\"]\n"),
                 "rel\\.toml:7: key 'relation\\[0\\]\\.with': relation identical names variant 'spot/gone', which does not exist");
}

TEST(CatalogueErrors, ShaderFileThatDoesNotExist) {
    expect_error(list_with("shader", header + "[slots]\nspecular = \"specular/nope.glsl\"\n"),
                 "shader\\.toml:6: key 'slots\\.specular': shader file 'specular/nope\\.glsl' does not exist");
}

TEST(CatalogueErrors, UnknownKeyAndStorage) {
    expect_error(list_with("key", header + "colour = 1\n"), "key\\.toml:5: unknown key 'colour'");
    expect_error(list_with("storage", header + "[lights]\nstorage = \"texture\"\n"), "unknown light storage 'texture'");
}

// Every closed set of names is read through its table: the message lists the known ones.
TEST(CatalogueErrors, UnknownNamesListTheKnownOnes) {
    expect_error(list_with("cull", header + "[lights]\nstorage = \"ssbo\"\ncull = \"tiles\"\n"),
                 "cull\\.toml:7: key 'lights\\.cull': unknown light culling 'tiles'; known: none, budget, range");
    expect_error(list_with("space", header + "[lights]\nspace = \"clip\"\n"),
                 "key 'lights\\.space': unknown light space 'clip'; known: eye, world");
    expect_error(list_with("relation", header + "[[relation]]\nkind = \"same\"\nwith = [\"a/b\"]\n"),
                 "unknown relation 'same'; known: identical, approximates, must_differ");
}
