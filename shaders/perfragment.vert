#version 430 core
// Lecture, "Per-Fragment Shading Implementation": pass eye-space position and
// normal on; all lighting happens per fragment.
layout(location = 0) in vec3 VertexPosition;
layout(location = 1) in vec3 VertexNormal;
out vec3 Position;
out vec3 Normal;
// Identical coverage and depth for every variant sharing this stage.
invariant gl_Position;
#include "common/transforms.glsl"
#include "@unit_normal=unit_normal/normalize.glsl"

void main() {
    Normal = unit_normal(NormalMatrix * VertexNormal);
    Position = (ModelViewMatrix * vec4(VertexPosition, 1.0)).xyz;
    gl_Position = MVP * vec4(VertexPosition, 1.0);
}
