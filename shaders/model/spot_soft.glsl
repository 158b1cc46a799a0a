// litbench-reference: model=spot_soft
// Soft-edged spot: full strength inside the inner cone, a linear ramp in
// cosine to the cutoff: clamp((cosAng - cosOuter) / (cosInner - cosOuter), 0, 1).
// Approximates the hard cone by design.
vec3 shade(vec3 p_eye, vec3 n) {
    vec3 v = normalize(-p_eye);
    vec3 color = vec3(0.0);
    for (int i = 0; i < light_count(); ++i) {
        vec3 s = light_vector(light_position(i), p_eye);
        float cosAng = dot(-s, spot_direction(i));
        float edge = clamp((cosAng - spot_cos_cutoff(i)) / (spot_cos_inner(i) - spot_cos_cutoff(i)), 0.0, 1.0);
        float spotScale = edge * pow(max(cosAng, 0.0), spot_exponent(i));
        float sDotN = max(dot(s, n), 0.0);
        vec3 diffuse = Material.Kd * sDotN;
        vec3 spec = vec3(0.0);
        if (sDotN > 0.0)
            spec = Material.Ks * specular_term(s, n, v, Material.Shininess);
        color += light_ambient(i) * Material.Ka + spotScale * attenuation(i, p_eye) * light_combine(i, diffuse, spec);
    }
    return color;
}
