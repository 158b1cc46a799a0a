#include "core/parse.hpp"

#include <charconv>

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

double parse_number(const std::string& what, const std::string& text) { return parse_whole<double>(what, text, "a number"); }

int parse_integer(const std::string& what, const std::string& text) { return parse_whole<int>(what, text, "an integer"); }

double parse_fraction(const std::string& what, const std::string& text) {
    if (text.ends_with('%')) return parse_number(what, text.substr(0, text.size() - 1)) / 100;
    return parse_number(what, text);
}

std::optional<std::pair<int, int>> parse_size(std::string_view text) {
    const auto whole = [](std::string_view s, int& out) {
        const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
        return ec == std::errc() && end == s.data() + s.size();
    };
    const auto x = text.find('x');
    int w = 0, h = 0;
    if (x == std::string_view::npos || !whole(text.substr(0, x), w) || !whole(text.substr(x + 1), h)) return std::nullopt;
    return std::pair{w, h};
}

}  // namespace litbench
