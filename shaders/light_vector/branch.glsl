// Lecture: "if(lightPosition.w == 0) s = lightPosition.xyz else s = lightPosition - vertex position"
vec3 light_vector(vec4 light_eye, vec3 p_eye) {
    if (light_eye.w == 0.0)
        return normalize(light_eye.xyz);
    return normalize(light_eye.xyz - p_eye);
}
