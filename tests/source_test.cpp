#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "program/source.hpp"
#include "test_support.hpp"

using namespace litbench;

namespace {

std::filesystem::path shader_tree() {
    const auto root = litbench::testing::temporary_folder("source");
    std::filesystem::create_directories(root / "parts");
    std::ofstream(root / "main.frag") << "#version 430 core\n#include \"parts/a.glsl\"\n#include \"@slot=parts/b.glsl\"\nvoid main() {}\n";
    std::ofstream(root / "parts/a.glsl") << "// a\n#include \"parts/b.glsl\"\nfloat a() { return 1.0; }\n";
    std::ofstream(root / "parts/b.glsl") << "// b\nfloat b() { return 2.0; }\n";
    std::ofstream(root / "parts/c.glsl") << "// c\n\nfloat c() { return 3.0 }\n";
    return root;
}

}  // namespace

TEST(Source, DefinesFollowVersionAndIncludesAppearOnce) {
    const auto root = shader_tree();
    const auto s = assemble_source(root, "main.frag", {}, {{"LIGHT_COUNT", "4"}});
    EXPECT_EQ(s.text.rfind("#version 430 core\n#define LIGHT_COUNT 4\n", 0), 0u) << s.text;
    EXPECT_EQ(s.text.find("float b()"), s.text.rfind("float b()")) << "b.glsl included twice";
    ASSERT_EQ(s.files.size(), 3u);
}

TEST(Source, SlotsAreFilledByTheVariant) {
    const auto root = shader_tree();
    const auto s = assemble_source(root, "main.frag", {{"slot", "parts/c.glsl"}}, {});
    EXPECT_NE(s.text.find("float c()"), std::string::npos);
}

TEST(Source, DriverLogsMapBackToOriginalFiles) {
    const auto root = shader_tree();
    const auto s = assemble_source(root, "main.frag", {{"slot", "parts/c.glsl"}}, {});
    const int c_index = 3;  // main, a, b, c in order of first inclusion
    ASSERT_EQ(s.files[c_index].filename(), "c.glsl");
    const std::string mesa = s.map_log(std::to_string(c_index) + ":3(27): error: syntax error");
    EXPECT_NE(mesa.find("parts/c.glsl:3: error: syntax error"), std::string::npos) << mesa;
    const std::string nvidia = s.map_log(std::to_string(c_index) + "(3) : error C0000: syntax error");
    EXPECT_NE(nvidia.find("parts/c.glsl:3: error C0000"), std::string::npos) << nvidia;
}

TEST(Source, MissingFilesAndSlotsAreInputErrors) {
    const auto root = shader_tree();
    std::ofstream(root / "needs.frag") << "#version 430 core\n#include \"@unfilled\"\n";
    std::ofstream(root / "missing.frag") << "#version 430 core\n#include \"parts/nope.glsl\"\n";
    EXPECT_THROW(assemble_source(root, "nope.frag", {}, {}), InputError);
    try {
        assemble_source(root, "needs.frag", {}, {});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("needs.frag:2: slot 'unfilled'"), std::string::npos) << e.what();
    }
    try {
        assemble_source(root, "missing.frag", {}, {});
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("missing.frag:2"), std::string::npos) << e.what();
    }
}
