#version 430 core
// The float64 reference's inputs: each pixel's interpolated eye-space position
// and normal (not renormalised: the reference does that in double), which
// mesh it belongs to, and whether the face is seen from the front. Paired with perfragment.vert, so coverage and
// interpolation are exactly those of the per-fragment variants.
in vec3 Position;
in vec3 Normal;
uniform float MeshIndex;
layout(location = 0) out vec4 GPosition;
layout(location = 1) out vec4 GNormal;

void main() {
    GPosition = vec4(Position, MeshIndex);
    GNormal = vec4(Normal, gl_FrontFacing ? 1.0 : -1.0);
}
