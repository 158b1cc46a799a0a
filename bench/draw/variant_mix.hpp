#pragma once
// A variant's static instruction mix as the catalogue lists it, no device
// needed: on its first scene at that scene's own light count, assembled for
// OpenGL 4.3's minimum limits. A run records each case's own instead.
#include "draw/render_case.hpp"
#include "program/instruction_mix.hpp"

namespace litbench {

ProgramMix variant_mix(InstructionMixes& mixes, const Catalogue& catalogue, const DataPaths& paths,
                                      const VariantSpec& variant);

// Whether the variant's light count is compiled into its fragment code (a
// loop bound or an array size from LIGHT_COUNT): its optimised SPIR-V for 2
// and 3 lights on its first scene differs. Where it is, each count is its own
// code, which the driver may compile differently (unroll short loops, not
// long ones), and a cost model over light counts spans several codes.
bool light_count_in_code(InstructionMixes& mixes, const Catalogue& catalogue, const DataPaths& paths,
                         const VariantSpec& variant);

}  // namespace litbench
