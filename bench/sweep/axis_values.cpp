#include "sweep/axis_values.hpp"

#include <algorithm>
#include <cmath>

#include <fmt/core.h>

#include "core/error.hpp"
#include "core/parse.hpp"

namespace litbench {
namespace {

// A range bigger than this is a typo, not a sweep.
constexpr std::size_t max_range_values = 10000;
// Integers a double holds exactly: an integer range's values are counted in doubles.
constexpr double max_exact_integer = 9007199254740992.0;  // 2^53

std::vector<std::string> split(const std::string& text, char by) {
    std::vector<std::string> parts;
    for (std::size_t at = 0; at <= text.size();) {
        const auto next = std::min(text.find(by, at), text.size());
        parts.push_back(text.substr(at, next - at));
        at = next + 1;
    }
    return parts;
}

bool is_integer(const std::string& text) {
    return !text.empty() && text.find_first_not_of("-0123456789") == std::string::npos;
}

std::string spelled(double value) { return fmt::format("{}", value); }

// start:stop[:step], the stop included when start + k*step lands on it, as nvbench does.
std::vector<std::string> range_values(const std::string& where, const std::string& body) {
    const auto parts = split(body, ':');
    if (parts.size() < 2 || parts.size() > 3) throw InputError(fmt::format("{}: a range is [start:stop] or [start:stop:step]", where));
    const bool integers = std::ranges::all_of(parts, is_integer);
    const double start = parse_number(where, parts[0]), stop = parse_number(where, parts[1]);
    const double step = parts.size() == 3 ? parse_number(where, parts[2]) : 1;
    if (step <= 0) throw InputError(fmt::format("{}: the step must be positive", where));
    if (stop < start) throw InputError(fmt::format("{}: the stop {} is below the start {}", where, parts[1], parts[0]));
    if (integers && std::max(std::abs(start), std::abs(stop)) > max_exact_integer)
        throw InputError(fmt::format("{}: an integer range must stay within +-{:.0f}", where, max_exact_integer));
    const double count = std::floor((stop - start) / step + 1e-9) + 1;
    if (count > max_range_values) throw InputError(fmt::format("{}: {:.0f} values; at most {}", where, count, max_range_values));
    std::vector<std::string> values;
    for (std::size_t k = 0; k < static_cast<std::size_t>(count); ++k) {
        const double v = start + static_cast<double>(k) * step;
        values.push_back(integers ? std::to_string(static_cast<long long>(v)) : spelled(v));
    }
    return values;
}

std::vector<std::string> listed_values(const std::string& where, const std::string& values) {
    const bool bracketed = values.size() >= 2 && values.front() == '[' && values.back() == ']';
    const std::string body = bracketed ? values.substr(1, values.size() - 2) : values;
    if (bracketed && body.find(':') != std::string::npos) return range_values(where, body);
    std::vector<std::string> list;
    for (const auto& v : split(body, ','))
        if (!v.empty()) list.push_back(v);
    if (list.empty()) throw InputError(fmt::format("{}: no values", where));
    return list;
}

std::string power_of_two(const std::string& where, const std::string& exponent) {
    const int e = parse_integer(where, exponent);
    if (e < 0 || e > 30) throw InputError(fmt::format("{}: exponent {} is outside 0..30", where, e));
    return std::to_string(1 << e);
}

}  // namespace

AxisArgument parse_axis_argument(const std::string& text) {
    const std::string where = fmt::format("--axis '{}'", text);
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw InputError(where + ": expected name=values, e.g. lights=1,8,64, lights=[1:64:2] or lights[pow2]=[0:6]");
    std::string name = text.substr(0, eq);
    bool pow2 = false;
    if (const auto bracket = name.find('['); bracket != std::string::npos) {
        if (name.substr(bracket) != "[pow2]") throw InputError(where + ": the only flag an axis name takes is [pow2]");
        name.resize(bracket);
        pow2 = true;
    }
    if (name.empty()) throw InputError(where + ": the axis has no name");
    AxisArgument axis{.name = name, .values = listed_values(where, text.substr(eq + 1))};
    if (pow2)
        for (auto& v : axis.values) v = power_of_two(where, v);
    return axis;
}

}  // namespace litbench
