#include "core/filter_pattern.hpp"

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {

std::regex filter_pattern(const std::string& option, const std::string& pattern) {
    try {
        return std::regex(pattern.empty() ? ".*" : pattern);
    } catch (const std::regex_error& e) {
        throw InputError(fmt::format("{} '{}': not a valid regular expression ({})", option, pattern, e.what()));
    }
}

}  // namespace litbench
