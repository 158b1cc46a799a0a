#version 430 core
// Per-vertex shading: interpolated colour; fog still per fragment.
in vec3 Color;
in vec3 Position;
layout(location = 0) out vec4 FragColor;
#include "@fog=fog/none.glsl"

void main() {
    FragColor = vec4(apply_fog(Color, Position), 1.0);
}
