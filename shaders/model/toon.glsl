// litbench-reference: model=toon
// Lecture, "Toon shading implementation": ambient plus banded diffuse,
// floor(sDotN * levels) / levels; no specular. sDotN = 1 exactly reaches a
// (levels+1)-th band.
// The `toon_input` slot shapes sDotN before banding: float toon_input(float).
#include "@toon_input=toon_input/lecture.glsl"
const int levels = TOON_LEVELS;
const float scaleFactor = 1.0 / levels;

vec3 shade(vec3 p_eye, vec3 n) {
    vec3 color = vec3(0.0);
    for (int i = 0; i < light_count(); ++i) {
        vec3 s = light_vector(light_position(i), p_eye);
        float sDotN = toon_input(dot(s, n));
        vec3 diffuse = Material.Kd * floor(sDotN * levels) * scaleFactor;
        color += light_ambient(i) * Material.Ka + attenuation(i, p_eye) * light_combine(i, diffuse, vec3(0.0));
    }
    return color;
}
