// litbench-reference: model=phong_sum
// Lecture: ambient + L * (diffuse + spec), specular only where s.n > 0,
// summed over the lights ("P_F = P_L1 + P_L2 + P_L3"), ambient per light.
vec3 shade(vec3 p_eye, vec3 n) {
    vec3 v = normalize(-p_eye);
    vec3 color = vec3(0.0);
    for (int i = 0; i < light_count(); ++i) {
        vec3 s = light_vector(light_position(i), p_eye);
        float sDotN = max(dot(s, n), 0.0);
        vec3 diffuse = Material.Kd * sDotN;
        vec3 spec = vec3(0.0);
        if (sDotN > 0.0)
            spec = Material.Ks * specular_term(s, n, v, Material.Shininess);
        color += light_ambient(i) * Material.Ka + attenuation(i, p_eye) * light_combine(i, diffuse, spec);
    }
    return color;
}
