#include "program/source.hpp"

#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

namespace fs = std::filesystem;

struct Assembler {
    const fs::path& root;
    const SlotFiles& slots;
    AssembledSource out;
    std::set<fs::path> included;  // each piece once, like #pragma once
    std::vector<fs::path> stack;  // for cycle errors

    int file_index(const fs::path& path) {
        out.files.push_back(path);
        return static_cast<int>(out.files.size()) - 1;
    }

    std::string resolve(const std::string& name, const fs::path& from, int line) const {
        if (name.empty() || name[0] != '@') return name;
        const auto eq = name.find('=');
        const std::string slot = name.substr(1, eq == std::string::npos ? std::string::npos : eq - 1);
        if (const auto it = slots.find(slot); it != slots.end()) return it->second;
        if (eq != std::string::npos) return name.substr(eq + 1);
        throw InputError(fmt::format("{}:{}: slot '{}' is not filled: the variant must set slots.{}",
                                     from.string(), line, slot, slot));
    }

    static std::vector<std::string> read_lines(const fs::path& path) {
        std::ifstream in(path);
        std::vector<std::string> lines;
        for (std::string line; std::getline(in, line);) lines.push_back(line);
        return lines;
    }

    void include(const std::string& name, const fs::path& from, int from_line) {
        const fs::path path = root / name;
        if (!fs::is_regular_file(path)) {
            const std::string where = from.empty() ? std::string("shader") : fmt::format("{}:{}", from.string(), from_line);
            throw InputError(fmt::format("{}: shader file '{}' does not exist", where, path.string()));
        }
        const fs::path canonical = fs::weakly_canonical(path);
        for (const auto& open : stack)
            if (open == canonical) throw InputError(fmt::format("{}:{}: #include cycle through {}", from.string(), from_line, name));
        if (!included.insert(canonical).second) return;
        stack.push_back(canonical);
        emit(path, read_lines(path));
        stack.pop_back();
    }

    void add_reference_terms(const fs::path& path, int line, const std::string& terms) {
        std::istringstream in(terms);
        for (std::string term; in >> term;) {
            const auto eq = term.find('=');
            if (eq == std::string::npos)
                throw InputError(fmt::format("{}:{}: litbench-reference terms are key=value, got '{}'", path.string(), line, term));
            const std::string key = term.substr(0, eq), value = term.substr(eq + 1);
            const auto [it, inserted] = out.reference_terms.emplace(key, value);
            if (!inserted && it->second != value)
                throw InputError(fmt::format("{}:{}: reference term {}={} contradicts {}={} from another piece", path.string(),
                                             line, key, value, key, it->second));
        }
    }

    void emit(const fs::path& path, const std::vector<std::string>& lines) {
        static const std::regex include_line(R"(^\s*#\s*include\s+"([^"]+)\"\s*$)");
        static const std::regex reference_line(R"(^\s*//\s*litbench-reference:\s*(.*)$)");
        const int index = file_index(path);
        out.text += fmt::format("#line 1 {}\n", index);
        for (std::size_t i = 0; i < lines.size(); ++i) {
            std::smatch match;
            const int line_number = static_cast<int>(i) + 1;
            if (std::regex_match(lines[i], match, reference_line)) add_reference_terms(path, line_number, match[1]);
            if (std::regex_match(lines[i], match, include_line)) {
                include(resolve(match[1], path, line_number), path, line_number);
                out.text += fmt::format("#line {} {}\n", line_number + 1, index);
            } else {
                out.text += lines[i] + "\n";
            }
        }
    }
};

}  // namespace

AssembledSource assemble_source(const fs::path& shader_root, const std::string& file, const SlotFiles& slots,
                                const Defines& defines) {
    const fs::path path = shader_root / file;
    if (!fs::is_regular_file(path)) throw InputError(fmt::format("shader file '{}' does not exist", path.string()));
    auto lines = Assembler::read_lines(path);
    if (lines.empty() || lines[0].find("#version") == std::string::npos)
        throw InputError(fmt::format("{}:1: a stage file must start with #version", path.string()));

    Assembler assembler{shader_root, slots, {}, {}, {}};
    assembler.included.insert(fs::weakly_canonical(path));
    assembler.stack.push_back(fs::weakly_canonical(path));
    assembler.out.text = lines[0] + "\n";
    for (const auto& [name, value] : defines) assembler.out.text += fmt::format("#define {} {}\n", name, value);
    lines[0] = "// #version (moved above the injected defines)";
    assembler.emit(path, lines);
    return std::move(assembler.out);
}

std::string AssembledSource::map_log(const std::string& driver_log) const {
    static const std::regex mesa(R"(^(\d+):(\d+)\(\d+\):\s*(.*)$)");
    static const std::regex nvidia(R"(^(\d+)\((\d+)\)\s*:\s*(.*)$)");
    std::istringstream in(driver_log);
    std::string mapped;
    for (std::string line; std::getline(in, line);) {
        std::smatch m;
        if (std::regex_match(line, m, mesa) || std::regex_match(line, m, nvidia)) {
            const auto index = std::stoul(m[1]);
            const std::string file = index < files.size() ? files[index].string() : "source " + m[1].str();
            mapped += fmt::format("{}:{}: {}\n", file, m[2].str(), m[3].str());
        } else if (!line.empty()) {
            mapped += line + "\n";
        }
    }
    return mapped;
}

}  // namespace litbench
