// Rules about litbench's own source that the compiler cannot check: a closed
// set of names becomes an enum where it is read (core/name_table.hpp), so no
// code past the data boundary compares a string against a name.
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

// Files that parse a format litbench does not own compare its words to the
// format's own keywords; each pair is one such (file under bench/, keyword).
const std::set<std::pair<std::string, std::string>> foreign_keywords = {
    // Wavefront OBJ statements.
    {"scene/obj_check.cpp", "mtllib"}, {"scene/obj_check.cpp", "usemtl"}, {"scene/obj_check.cpp", "v"},
    {"scene/obj_check.cpp", "vn"},     {"scene/obj_check.cpp", "vt"},     {"scene/obj_check.cpp", "f"},
    // SPIR-V opcodes in spirv-dis's text.
    {"program/instruction_mix.cpp", "OpTypePointer"}, {"program/instruction_mix.cpp", "OpFunction"},
    {"program/instruction_mix.cpp", "OpLabel"},       {"program/instruction_mix.cpp", "OpFunctionEnd"},
    {"program/instruction_mix.cpp", "OpLoopMerge"},   {"program/instruction_mix.cpp", "OpExtInst"},
    {"program/instruction_mix.cpp", "OpLoad"},        {"program/instruction_mix.cpp", "OpDecorate"},
    {"program/instruction_mix.cpp", "Uniform"},  // a storage class
    // Google Benchmark's JSON: its run types and aggregate names.
    {"results/run_results.cpp", "iteration"}, {"results/run_results.cpp", "aggregate"},
    {"results/run_results.cpp", "median"},    {"results/dashboard_formats.cpp", "aggregate"},
    // --shard's keyword beside "i/n".
    {"sweep/shard.cpp", "auto"},
    // SQLite's answer to PRAGMA quick_check on a sound database.
    {"history/history_store.cpp", "ok"},
};

struct StringCompare {
    std::string file;  // under bench/
    int line;
    std::string literal;
};

// `x == "name"` and `"name" != x`, for literals that start with a letter:
// file extensions (".png"), "-" for stdin and the like are not names.
std::vector<StringCompare> string_compares(const fs::path& bench) {
    const std::regex after(R"((==|!=)\s*"([A-Za-z][^"]*)\")"), before(R"("([A-Za-z][^"]*)\"\s*(==|!=))");
    std::vector<StringCompare> found;
    for (const auto& entry : fs::recursive_directory_iterator(bench)) {
        const std::string ext = entry.path().extension().string();
        if (ext != ".cpp" && ext != ".hpp") continue;
        const std::string file = fs::relative(entry.path(), bench).generic_string();
        std::istringstream lines(lt::read_text(entry.path()));
        std::string text;
        for (int line = 1; std::getline(lines, text); ++line) {
            for (std::sregex_iterator m(text.begin(), text.end(), after), end; m != end; ++m) found.push_back({file, line, (*m)[2]});
            for (std::sregex_iterator m(text.begin(), text.end(), before), end; m != end; ++m) found.push_back({file, line, (*m)[1]});
        }
    }
    return found;
}

}  // namespace

TEST(SourceRules, NoStringCompareOnANameOutsideTheNameTables) {
    const fs::path bench = fs::path(LITBENCH_DATA_DIR) / "bench";
    const std::vector<StringCompare> compares = string_compares(bench);
    ASSERT_FALSE(compares.empty()) << "the scan found none of the foreign keywords: it is not reading " << bench;
    for (const StringCompare& c : compares)
        EXPECT_TRUE(foreign_keywords.contains({c.file, c.literal}))
            << "bench/" << c.file << ":" << c.line << " compares a string with \"" << c.literal
            << "\": read a closed set of names into an enum through a name table (core/name_table.hpp)";
}

// The scan itself: it must see both orders and skip what is not a name.
TEST(SourceRules, TheScanFindsCompareInBothOrders) {
    const fs::path folder = lt::temporary_folder("source-rules");
    fs::create_directories(folder / "x");
    std::ofstream(folder / "x/a.cpp") << "if (m.fog == \"linear_z\") {}\nif (\"toon\" != model) {}\nif (ext == \".png\") {}\n";
    const std::vector<StringCompare> found = string_compares(folder);
    ASSERT_EQ(found.size(), 2u);
    EXPECT_EQ(found[0].literal, "linear_z");
    EXPECT_EQ(found[0].line, 1);
    EXPECT_EQ(found[1].literal, "toon");
    EXPECT_EQ(found[1].file, "x/a.cpp");
}
