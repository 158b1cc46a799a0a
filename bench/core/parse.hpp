#pragma once
// Whole-string numbers from the command line and axis values: "8" and "0.5"
// parse, "8x", "", "nan" and "inf" are InputErrors naming `what`.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <utility>

namespace litbench {

double parse_number(const std::string& what, const std::string& text);
int parse_integer(const std::string& what, const std::string& text);
// "0.02" or "2%" -> 0.02.
double parse_fraction(const std::string& what, const std::string& text);
// "4G", "512m", "1.5G", "64K" (binary multiples) or a plain number of bytes; at least 1.
std::uint64_t parse_bytes(const std::string& what, const std::string& text);

// "800x600" -> {800, 600}; nothing unless two whole positive integers stand
// either side of one 'x'. The one size parser: --size, --set size=, size axes
// and stress cases all read through it.
std::optional<std::pair<int, int>> parse_size(std::string_view text);

}  // namespace litbench
