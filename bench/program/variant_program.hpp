#pragma once
// From a variant and the case it is drawn for to assembled GLSL: the variant's
// slots and defines, its params as UPPERCASE defines, and the light counts.
#include <map>
#include <string>

#include "program/program.hpp"
#include "spec/catalogue.hpp"

namespace litbench {

struct ProgramCase {
    int light_count = 1;
    int max_lights = 1;                     // array-at-maximum-size storage
    std::map<std::string, double> params;   // overrides of the variant's [params]
    Defines features;                       // FEATURE_* of the scene drawn
};

Defines variant_defines(const VariantSpec& variant, const ProgramCase& program_case);
ProgramSources variant_sources(const VariantSpec& variant, const DataPaths& paths, const ProgramCase& program_case);

}  // namespace litbench
