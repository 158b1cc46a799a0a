#version 430 core
// Per-vertex (Gouraud): the lecture's first form. The reflection model runs
// once per vertex and the colour is interpolated, which smears highlights.
layout(location = 0) in vec3 VertexPosition;
layout(location = 1) in vec3 VertexNormal;
out vec3 Color;
out vec3 Position;
invariant gl_Position;
#include "common/transforms.glsl"
#include "common/material.glsl"
#include "@lights=lights/single.glsl"
#include "@light_vector=light_vector/wmul.glsl"
#include "@attenuation=attenuation/none.glsl"
#include "@specular=specular/blinn.glsl"
#include "@model=model/phong_sum.glsl"
#include "@unit_normal=unit_normal/normalize.glsl"

void main() {
    Position = (ModelViewMatrix * vec4(VertexPosition, 1.0)).xyz;
    Color = shade(Position, unit_normal(NormalMatrix * VertexNormal));
    gl_Position = MVP * vec4(VertexPosition, 1.0);
}
