// litbench-reference: model=scene
// One shader for every scene: spot cones, attenuation and specular behind
// branches on the Features uniforms (dynamically uniform), the lights' kinds
// read from the storage. Pairs with model/specialised.glsl, which drops what
// the scene lacks at compile time.
#include "common/feature_uniforms.glsl"

vec3 shade(vec3 p_eye, vec3 n) {
    vec3 v = normalize(-p_eye);
    vec3 color = vec3(0.0);
    for (int i = 0; i < light_count(); ++i) {
        vec4 position = light_position(i);
        vec3 s = normalize(position.xyz - p_eye * position.w);
        float scale = 1.0;
        if (Features.Spot != 0 && light_is_spot(i)) {
            float cosAng = dot(-s, spot_direction(i));
            scale = cosAng > spot_cos_cutoff(i) ? pow(cosAng, spot_exponent(i)) : 0.0;
        }
        if (Features.Attenuation != 0 && position.w != 0.0) {
            float d = length(position.xyz - p_eye);
            vec3 k = light_falloff(i);
            scale /= k.x + k.y * d + k.z * d * d;
        }
        float sDotN = max(dot(s, n), 0.0);
        vec3 diffuse = scale > 0.0 ? Material.Kd * sDotN : vec3(0.0);
        vec3 spec = vec3(0.0);
        if (Features.Specular != 0 && scale > 0.0 && sDotN > 0.0)
            spec = Material.Ks * specular_term(s, n, v, Material.Shininess);
        color += light_ambient(i) * Material.Ka + scale * light_combine(i, diffuse, spec);
    }
    return color;
}
