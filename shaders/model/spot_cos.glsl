// litbench-reference: model=spot_hard
// Spot test without acos: cosAng > cos(Cutoff), the cosine computed once on
// the host (REFERENCE.md section 2). Same cone, no transcendental per fragment.
vec3 shade(vec3 p_eye, vec3 n) {
    vec3 v = normalize(-p_eye);
    vec3 color = vec3(0.0);
    for (int i = 0; i < light_count(); ++i) {
        vec3 s = light_vector(light_position(i), p_eye);
        float cosAng = dot(-s, spot_direction(i));
        float spotScale = 0.0;
        vec3 diffuse = vec3(0.0), spec = vec3(0.0);
        if (cosAng > spot_cos_cutoff(i)) {
            spotScale = pow(cosAng, spot_exponent(i));
            float sDotN = max(dot(s, n), 0.0);
            diffuse = Material.Kd * sDotN;
            if (sDotN > 0.0)
                spec = Material.Ks * specular_term(s, n, v, Material.Shininess);
        }
        color += light_ambient(i) * Material.Ka + spotScale * attenuation(i, p_eye) * light_combine(i, diffuse, spec);
    }
    return color;
}
