#include "program/variant_program.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

std::string upper(std::string text) {
    std::ranges::transform(text, text.begin(), [](unsigned char c) { return static_cast<char>(std::toupper(c)); });
    return text;
}

// Integral values print without a decimal point so they can size arrays and
// bound loops; others keep full float precision.
std::string glsl_number(double value) {
    if (value == static_cast<double>(static_cast<long long>(value))) return std::to_string(static_cast<long long>(value));
    return fmt::format("{:.9g}", value);
}

}  // namespace

Defines variant_defines(const VariantSpec& variant, const ProgramCase& program_case) {
    Defines defines = variant.defines;
    std::map<std::string, double> params;
    for (const auto& [name, p] : variant.params) params[name] = p.value;
    for (const auto& [name, value] : program_case.params) {
        const auto it = variant.params.find(name);
        if (it == variant.params.end())
            throw InputError(fmt::format("{}: variant '{}' has no parameter '{}' to set", variant.file.string(), variant.id, name));
        if (it->second.outside(value))
            throw InputError(fmt::format("{}: parameter '{}' must be within [{}, {}], got {}", variant.file.string(), name,
                                         it->second.min, it->second.max, value));
        params[name] = value;
    }
    for (const auto& [name, value] : params) defines.emplace_back(upper(name), glsl_number(value));
    defines.emplace_back("LIGHT_COUNT", std::to_string(program_case.light_count));
    // GLSL arrays cannot be empty; the loops still run LIGHT_COUNT times.
    defines.emplace_back("LIGHT_ARRAY_SIZE", std::to_string(std::max(program_case.light_count, 1)));
    defines.emplace_back("MAX_LIGHTS", std::to_string(std::max(program_case.max_lights, 1)));
    defines.insert(defines.end(), program_case.features.begin(), program_case.features.end());
    return defines;
}

ProgramSources variant_sources(const VariantSpec& variant, const DataPaths& paths, const ProgramCase& program_case) {
    const Defines defines = variant_defines(variant, program_case);
    return {assemble_source(paths.shaders(), variant.vertex, variant.slots, defines),
            assemble_source(paths.shaders(), variant.fragment, variant.slots, defines)};
}

}  // namespace litbench
