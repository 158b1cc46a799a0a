// Small files, small functions: no file under bench/ over 400 lines and no
// function over 60, C++ and Python alike, so that a reader sees one job at once.
#include <algorithm>
#include <filesystem>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

constexpr int max_file_lines = 400, max_function_lines = 60;

struct Function {
    int first_line = 0, lines = 0;
    std::string head;
};

std::vector<std::string> lines_of(const std::string& text) {
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    return lines;
}

// Comments and the insides of string and character literals, which may hold braces.
std::string code_of(const std::string& line) {
    static const std::regex literal(R"("(\\.|[^"\\])*"|'(\\.|[^'\\])*')");
    const std::string code = std::regex_replace(line, literal, "\"\"");
    const std::size_t comment = code.find("//");
    return comment == std::string::npos ? code : code.substr(0, comment);
}

// A C++ function body: a brace opened at namespace or class level on a line
// with a closing parenthesis (a signature), closed by its matching brace.
std::vector<Function> cpp_functions(const std::vector<std::string>& lines) {
    static const std::regex scope(R"(^\s*(namespace|extern|struct|class|enum|union)\b)");
    std::vector<Function> out;
    std::vector<bool> is_function;  // per open brace
    Function current;
    for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
        const std::string code = code_of(lines[i]);
        for (const char c : code) {
            if (c == '{') {
                const bool inside = std::ranges::find(is_function, true) != is_function.end();
                const bool starts = !inside && !std::regex_search(code, scope) && code.find(')') != std::string::npos;
                if (starts) current = {.first_line = i + 1, .head = lines[i]};
                is_function.push_back(starts);
            } else if (c == '}' && !is_function.empty()) {
                if (is_function.back()) out.push_back({current.first_line, i + 2 - current.first_line, current.head});
                is_function.pop_back();
            }
        }
    }
    return out;
}

// A Python def: from its line to its last line indented deeper.
std::vector<Function> python_functions(const std::vector<std::string>& lines) {
    static const std::regex def(R"(^(\s*)def )");
    std::vector<Function> out;
    for (int i = 0; i < static_cast<int>(lines.size()); ++i) {
        std::smatch m;
        if (!std::regex_search(lines[i], m, def)) continue;
        const std::size_t indent = m[1].length();
        int last = i;
        for (int j = i + 1; j < static_cast<int>(lines.size()); ++j) {
            const std::string& l = lines[j];
            const std::size_t text = l.find_first_not_of(' ');
            if (text == std::string::npos) continue;
            if (text <= indent) break;
            last = j;
        }
        out.push_back({i + 1, last - i + 1, lines[i]});
    }
    return out;
}

struct SourceFile {
    fs::path path;
    std::vector<std::string> lines;
};

std::vector<SourceFile> bench_sources() {
    std::vector<SourceFile> out;
    for (const auto& entry : fs::recursive_directory_iterator(fs::path(LITBENCH_DATA_DIR) / "bench")) {
        const std::string ext = entry.path().extension().string();
        if (ext == ".cpp" || ext == ".hpp" || ext == ".py") out.push_back({entry.path(), lines_of(lt::read_text(entry.path()))});
    }
    return out;
}

}  // namespace

TEST(SourceSize, NoFileOverFourHundredLinesAndNoFunctionOverSixty) {
    const std::vector<SourceFile> sources = bench_sources();
    ASSERT_GT(sources.size(), 100u) << "the scan is not reading bench/";
    std::size_t functions = 0;
    for (const SourceFile& f : sources) {
        const std::string name = fs::relative(f.path, LITBENCH_DATA_DIR).generic_string();
        EXPECT_LE(static_cast<int>(f.lines.size()), max_file_lines) << name;
        const std::vector<Function> found = f.path.extension() == ".py" ? python_functions(f.lines) : cpp_functions(f.lines);
        functions += found.size();
        for (const Function& fn : found) EXPECT_LE(fn.lines, max_function_lines) << name << ":" << fn.first_line << ": " << fn.head;
    }
    EXPECT_GT(functions, 1000u) << "the scan finds too few functions to be reading them";
}

// The scan itself: it must measure a function, skip a class, a namespace
// and braces in strings and comments, and end a Python def at its dedent.
TEST(SourceSize, TheScanMeasuresFunctionsAndNothingElse) {
    const std::vector<Function> cpp = cpp_functions(lines_of("namespace n {\n"
                                                             "struct S {\n"
                                                             "    int f() const {\n"
                                                             "        return 1;  // }\n"
                                                             "    }\n"
                                                             "};\n"
                                                             "void g(int x) {\n"
                                                             "    if (x) { h(\"{\"); }\n"
                                                             "}\n"
                                                             "}  // namespace n\n"));
    ASSERT_EQ(cpp.size(), 2u);
    EXPECT_EQ(cpp[0].first_line, 3);
    EXPECT_EQ(cpp[0].lines, 3);
    EXPECT_EQ(cpp[1].first_line, 7);
    EXPECT_EQ(cpp[1].lines, 3);
    const std::vector<Function> py = python_functions(lines_of("def f(x):\n    y = x\n\n    return y\n\n\ndef g():\n    pass\n"));
    ASSERT_EQ(py.size(), 2u);
    EXPECT_EQ(py[0].lines, 4);
    EXPECT_EQ(py[1].lines, 2);
}
