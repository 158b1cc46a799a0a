#version 430 core
// Per-fragment (Phong interpolation): the reflection model evaluated at each
// fragment from the interpolated position and renormalised normal.
in vec3 Position;
in vec3 Normal;
layout(location = 0) out vec4 FragColor;
#include "common/material.glsl"
#include "@lights=lights/single.glsl"
#include "@light_vector=light_vector/wmul.glsl"
#include "@attenuation=attenuation/none.glsl"
#include "@specular=specular/blinn.glsl"
#include "@model=model/phong_sum.glsl"
#include "@fog=fog/none.glsl"
#include "@unit_normal=unit_normal/normalize.glsl"
#include "@surface_side=surface_side/one_sided.glsl"

#include "common/shader_clock.glsl"

void main() {
    LITBENCH_CLOCK_BEGIN
    vec3 lit = shade(Position, facing_normal(unit_normal(Normal)));
    LITBENCH_CLOCK_END
    FragColor = vec4(apply_fog(lit, Position), 1.0);
}
