#pragma once
// --filter style regexes: empty matches everything, and a malformed pattern
// is an input error naming the option, not an escaped std::regex_error.
#include <regex>
#include <string>

namespace litbench {

std::regex filter_pattern(const std::string& option, const std::string& pattern);

}  // namespace litbench
