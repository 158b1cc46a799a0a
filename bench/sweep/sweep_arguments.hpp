#pragma once
// The command line's words for a sweep, parsed in the library so that the
// fuzz targets and the tests reach the same code as `litbench`. Each failure
// is an InputError naming the option and the expected form.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace litbench {

// --size "800x600": both sides positive.
std::pair<int, int> size_argument(const std::string& text);
// --set "lights=8": a key and a value, neither empty.
std::pair<std::string, std::string> assignment_argument(const std::string& text);
// --axis "lights=1,8,64" or nvbench's forms (axis_values.hpp): the values into axes[name].
void add_axis_argument(const std::string& text, std::map<std::string, std::vector<std::string>>& axes);

}  // namespace litbench
