// litbench-reference: model=scene
// The uber-shader's math specialised for the scene drawn: the FEATURE_*
// defines (SceneFeatures on the host) remove the spot test, the attenuation
// and the specular term at compile time when the scene has none. Same
// arithmetic in the same order as model/uber.glsl where a feature is on.
vec3 shade(vec3 p_eye, vec3 n) {
    vec3 v = normalize(-p_eye);
    vec3 color = vec3(0.0);
    for (int i = 0; i < light_count(); ++i) {
        vec4 position = light_position(i);
#if FEATURE_DIRECTIONAL && (FEATURE_POINT || FEATURE_SPOT)
        vec3 s = normalize(position.xyz - p_eye * position.w);
#elif FEATURE_DIRECTIONAL
        vec3 s = normalize(position.xyz);
#else
        vec3 s = normalize(position.xyz - p_eye);
#endif
        float scale = 1.0;
#if FEATURE_SPOT
        if (light_is_spot(i)) {
            float cosAng = dot(-s, spot_direction(i));
            scale = cosAng > spot_cos_cutoff(i) ? pow(cosAng, spot_exponent(i)) : 0.0;
        }
#endif
#if FEATURE_ATTENUATION
        if (position.w != 0.0) {
            float d = length(position.xyz - p_eye);
            vec3 k = light_falloff(i);
            scale /= k.x + k.y * d + k.z * d * d;
        }
#endif
        float sDotN = max(dot(s, n), 0.0);
        vec3 diffuse = scale > 0.0 ? Material.Kd * sDotN : vec3(0.0);
        vec3 spec = vec3(0.0);
#if FEATURE_SPECULAR
        if (scale > 0.0 && sDotN > 0.0)
            spec = Material.Ks * specular_term(s, n, v, Material.Shininess);
#endif
        color += light_ambient(i) * Material.Ka + scale * light_combine(i, diffuse, spec);
    }
    return color;
}
