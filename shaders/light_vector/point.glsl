// Lecture: "... and one for point light": s = lightPosition - vertex position.
vec3 light_vector(vec4 light_eye, vec3 p_eye) {
    return normalize(light_eye.xyz - p_eye);
}
