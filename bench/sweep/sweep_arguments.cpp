#include "sweep/sweep_arguments.hpp"

#include <fmt/core.h>

#include "core/error.hpp"
#include "core/parse.hpp"
#include "sweep/axis_values.hpp"

namespace litbench {

std::pair<int, int> size_argument(const std::string& text) {
    const auto size = parse_size(text);
    if (!size) throw InputError(fmt::format("--size '{}': expected WIDTHxHEIGHT with positive sides, e.g. 800x600", text));
    return *size;
}

std::pair<std::string, std::string> assignment_argument(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw InputError(fmt::format("--set '{}': expected key=value, e.g. lights=8", text));
    return {text.substr(0, eq), text.substr(eq + 1)};
}

void add_axis_argument(const std::string& text, std::map<std::string, std::vector<std::string>>& axes) {
    AxisArgument axis = parse_axis_argument(text);
    auto& list = axes[axis.name];
    list.insert(list.end(), axis.values.begin(), axis.values.end());
}

}  // namespace litbench
