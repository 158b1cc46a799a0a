#pragma once
// Aligned plain-text tables and progress lines for the terminal.
#include <string>
#include <vector>

#include "compare/catalogue_check.hpp"

namespace litbench::cli {

class Table {
public:
    explicit Table(std::vector<std::string> header) : rows_{std::move(header)} {}
    void add(std::vector<std::string> row) { rows_.push_back(std::move(row)); }
    // Lines of at most `max_width` characters: the last column is cut to fit, ending in "...".
    void print(std::size_t max_width = std::string::npos) const;

private:
    std::vector<std::vector<std::string>> rows_;
};

// On a terminal: one line rewritten in place; otherwise nothing (tables follow).
Progress progress_printer();
void end_progress();  // clears the progress line, if any

}  // namespace litbench::cli
