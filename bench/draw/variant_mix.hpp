#pragma once
// A variant's static instruction mix as the catalogue lists it, no device
// needed: on its first scene at that scene's own light count, assembled for
// OpenGL 4.3's minimum limits. A run records each case's own instead.
#include "draw/render_case.hpp"
#include "program/instruction_mix.hpp"

namespace litbench {

ProgramMix variant_mix(InstructionMixes& mixes, const Catalogue& catalogue, const DataPaths& paths,
                                      const VariantSpec& variant);

}  // namespace litbench
