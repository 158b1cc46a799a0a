// litbench-reference: model=toon
// The lecture's toon shading with sDotN clamped just below 1, so a normal
// facing the light exactly cannot reach a (levels+1)-th band.
const int levels = TOON_LEVELS;
const float scaleFactor = 1.0 / levels;

vec3 shade(vec3 p_eye, vec3 n) {
    vec3 color = vec3(0.0);
    for (int i = 0; i < light_count(); ++i) {
        vec3 s = light_vector(light_position(i), p_eye);
        float sDotN = clamp(dot(s, n), 0.0, 0.99999994);
        vec3 diffuse = Material.Kd * floor(sDotN * levels) * scaleFactor;
        color += light_ambient(i) * Material.Ka + attenuation(i, p_eye) * light_combine(i, diffuse, vec3(0.0));
    }
    return color;
}
