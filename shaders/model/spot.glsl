// litbench-reference: model=spot
#include "@spot_cone"
// Lecture, blinnPhongSpot: ambient + spotScale * Spot.L * (diffuse + spec),
// with diffuse and specular only inside the cone. How the cone is tested is
// the `spot_cone` slot: float spot_scale(int i, float cosAng), 0 outside.
vec3 shade(vec3 p_eye, vec3 n) {
    vec3 v = normalize(-p_eye);
    vec3 color = vec3(0.0);
    for (int i = 0; i < light_count(); ++i) {
        vec3 s = light_vector(light_position(i), p_eye);
        float cosAng = dot(-s, spot_direction(i));
        float spotScale = spot_scale(i, cosAng);
        vec3 diffuse = vec3(0.0), spec = vec3(0.0);
        if (spotScale > 0.0) {
            float sDotN = max(dot(s, n), 0.0);
            diffuse = Material.Kd * sDotN;
            if (sDotN > 0.0)
                spec = Material.Ks * specular_term(s, n, v, Material.Shininess);
        }
        color += light_ambient(i) * Material.Ka + spotScale * attenuation(i, p_eye) * light_combine(i, diffuse, spec);
    }
    return color;
}
