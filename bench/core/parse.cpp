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

}  // namespace litbench
