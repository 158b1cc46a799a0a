#version 430 core
// World-space formulation, per fragment. The models shade with the eye at
// the origin, so they get p = WorldPosition - CameraPosition and lights
// relative to the float camera: differences of nearby floats are exact
// (Sterbenz), so the error is exactly that of float world coordinates, which
// grows with the distance from the origin (docs/shading.md, Numerical pitfalls). Lighting
// is rotation invariant, so world axes shade like eye axes; z-based fog is not
// (only distance-based fog slots fit this stage).
in vec3 WorldPosition;
in vec3 WorldNormal;
uniform vec3 CameraPosition;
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
    vec3 p = WorldPosition - CameraPosition;
    LITBENCH_CLOCK_BEGIN
    vec3 lit = shade(p, facing_normal(unit_normal(WorldNormal)));
    LITBENCH_CLOCK_END
    FragColor = vec4(apply_fog(lit, p), 1.0);
}
