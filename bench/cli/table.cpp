#include "cli/table.hpp"

#include <unistd.h>

#include <algorithm>
#include <cstdio>

#include <fmt/core.h>

namespace litbench::cli {

void Table::print(std::size_t max_width) const {
    std::vector<std::size_t> widths;
    for (const auto& row : rows_)
        for (std::size_t c = 0; c < row.size(); ++c) {
            if (widths.size() <= c) widths.push_back(0);
            widths[c] = std::max(widths[c], row[c].size());
        }
    for (const auto& row : rows_) {
        std::string line;
        for (std::size_t c = 0; c < row.size(); ++c)
            line += c + 1 == row.size() ? row[c] : fmt::format("{:<{}}  ", row[c], widths[c]);
        if (line.size() > max_width) line = line.substr(0, max_width - 3) + "...";
        fmt::print("{}\n", line);
    }
}

Progress progress_printer() {
    if (!::isatty(STDERR_FILENO)) return {};
    return [](const std::string& line) {
        fmt::print(stderr, "\r\033[K{}", line);
        std::fflush(stderr);
    };
}

void end_progress() {
    if (::isatty(STDERR_FILENO)) fmt::print(stderr, "\r\033[K");
}

}  // namespace litbench::cli
