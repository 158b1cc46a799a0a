#include "core/parse.hpp"

#include <charconv>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {

double parse_number(const std::string& what, const std::string& text) {
    double value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size())
        throw InputError(fmt::format("{}: '{}' is not a number", what, text));
    return value;
}

int parse_integer(const std::string& what, const std::string& text) {
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (text.empty() || ec != std::errc() || end != text.data() + text.size())
        throw InputError(fmt::format("{}: '{}' is not an integer", what, text));
    return value;
}

}  // namespace litbench
