#pragma once
// A third clock: GL_ARB_shader_clock read around the lighting code, in an
// instrumented build of the case's own program (shaders/common/shader_clock.glsl),
// so the program that is measured stays untouched. The ticks are the
// device's (cycles on a GPU; on llvmpipe its CPU's counter, read once per
// SIMD block): whether they follow the measured time is for the run to
// validate (results/cost_model.hpp), not assumed.
#include <optional>

#include "draw/render_case.hpp"

namespace litbench {

// The case's sources with GL_ARB_shader_clock enabled and LITBENCH_SHADER_CLOCK defined.
ProgramSources clock_instrumented(const ProgramSources& sources);

// Mean clock ticks of the lighting code per fragment shader invocation over
// one frame; nullopt where the context lacks GL_ARB_shader_clock or the
// fragment stage clocks nothing (lighting per vertex).
std::optional<double> clocked_ticks_per_fragment(GlContext& context, const PreparedCase& prepared);

}  // namespace litbench
