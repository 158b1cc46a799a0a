// Lecture: "s = lightPosition - (vertex position * lightPosition.w)": one
// expression for directional (w = 0) and point (w = 1) lights, no branch.
vec3 light_vector(vec4 light_eye, vec3 p_eye) {
    return normalize(light_eye.xyz - p_eye * light_eye.w);
}
