#include "core/parse.hpp"

#include <cctype>
#include <charconv>
#include <cmath>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

template <class T>
T parse_whole(const std::string& what, const std::string& text, const char* kind) {
    T value{};
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size())
        throw InputError(fmt::format("{}: '{}' is not {}", what, text, kind));
    return value;
}

}  // namespace

// from_chars reads "nan" and "inf" too; no option or axis value means either.
double parse_number(const std::string& what, const std::string& text) {
    const double value = parse_whole<double>(what, text, "a number");
    if (!std::isfinite(value)) throw InputError(fmt::format("{}: '{}' is not a finite number", what, text));
    return value;
}

int parse_integer(const std::string& what, const std::string& text) { return parse_whole<int>(what, text, "an integer"); }

double parse_fraction(const std::string& what, const std::string& text) {
    if (text.ends_with('%')) return parse_number(what, text.substr(0, text.size() - 1)) / 100;
    return parse_number(what, text);
}

std::uint64_t parse_bytes(const std::string& what, const std::string& text) {
    constexpr std::pair<char, double> units[] = {{'K', 0x1p10}, {'M', 0x1p20}, {'G', 0x1p30}, {'T', 0x1p40}};
    std::string_view number = text;
    double scale = 1;
    for (const auto& [unit, factor] : units)
        if (!number.empty() && std::toupper(static_cast<unsigned char>(number.back())) == unit) {
            scale = factor;
            number.remove_suffix(1);
        }
    double value = 0;
    const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), value);
    value *= scale;
    // Below 2^63, so the conversion is exact in range.
    if (number.empty() || ec != std::errc() || end != number.data() + number.size() || !(value >= 1) || !(value < 0x1p63))
        throw InputError(fmt::format("{}: '{}' is not a size such as 4G, 512M, 64K or a number of bytes", what, text));
    return static_cast<std::uint64_t>(value);
}

std::optional<std::pair<int, int>> parse_size(std::string_view text) {
    const auto whole = [](std::string_view s, int& out) {
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
        return ec == std::errc() && end == s.data() + s.size();
    };
    const auto x = text.find('x');
    int w = 0, h = 0;
    if (x == std::string_view::npos || !whole(text.substr(0, x), w) || !whole(text.substr(x + 1), h)) return std::nullopt;
    if (w <= 0 || h <= 0) return std::nullopt;
    return std::pair{w, h};
}

}  // namespace litbench
