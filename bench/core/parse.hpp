#pragma once
// Whole-string numbers from the command line and axis values: "8" and "0.5"
// parse, "8x" and "" are InputErrors naming `what`.
#include <string>

namespace litbench {

double parse_number(const std::string& what, const std::string& text);
int parse_integer(const std::string& what, const std::string& text);

}  // namespace litbench
