#pragma once
// What a variant gives its shaders, as the variant file says it: the pieces
// that fill the slots of a shared shader, and #defines. program/source.hpp
// assembles them into GLSL.
#include <map>
#include <string>
#include <utility>
#include <vector>

namespace litbench {

using Defines = std::vector<std::pair<std::string, std::string>>;  // name, value; order kept
using SlotFiles = std::map<std::string, std::string>;             // slot name -> path under shaders/

}  // namespace litbench
