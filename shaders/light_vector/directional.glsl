// Lecture: "Write separate shaders, one for directional light": the light's
// position is its direction, nothing depends on the fragment.
vec3 light_vector(vec4 light_eye, vec3 p_eye) {
    return normalize(light_eye.xyz);
}
