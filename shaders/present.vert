#version 430 core
// The viewer's presentation pass: one triangle that covers the window, built
// from gl_VertexID so no vertex buffer is needed.
void main() {
    const vec2 corner = vec2((gl_VertexID << 1) & 2, gl_VertexID & 2);
    gl_Position = vec4(corner * 2.0 - 1.0, 0.0, 1.0);
}
