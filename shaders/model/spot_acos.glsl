// litbench-reference: model=spot_hard
// Lecture, blinnPhongSpot: angle = acos(cosAng); lit when angle < Cutoff,
// scaled by cosAng^Exponent. acos of a dot rounded above 1 is NaN, which makes
// both comparisons false: a dark pixel can appear on the cone's axis.
vec3 shade(vec3 p_eye, vec3 n) {
    vec3 v = normalize(-p_eye);
    vec3 color = vec3(0.0);
    for (int i = 0; i < light_count(); ++i) {
        vec3 s = light_vector(light_position(i), p_eye);
        float cosAng = dot(-s, spot_direction(i));
        float angle = acos(cosAng);
        float spotScale = 0.0;
        vec3 diffuse = vec3(0.0), spec = vec3(0.0);
        if (angle < spot_cutoff(i)) {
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
