#version 430 core
// World-space formulation: positions and normals leave the vertex stage in
// world coordinates (the model matrix applied in float on the GPU), as in
// shaders that light in world space. gl_Position still comes from the
// host-composed MVP, so coverage is that of every other per-fragment variant.
layout(location = 0) in vec3 VertexPosition;
layout(location = 1) in vec3 VertexNormal;
out vec3 WorldPosition;
out vec3 WorldNormal;
invariant gl_Position;
#include "common/transforms.glsl"
#include "@unit_normal=unit_normal/normalize.glsl"
uniform mat4 ModelMatrix;
uniform mat3 WorldNormalMatrix;

void main() {
    WorldNormal = unit_normal(WorldNormalMatrix * VertexNormal);
    WorldPosition = (ModelMatrix * vec4(VertexPosition, 1.0)).xyz;
    gl_Position = MVP * vec4(VertexPosition, 1.0);
}
