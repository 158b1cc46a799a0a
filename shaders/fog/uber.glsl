// litbench-reference: fog=scene
// The lecture's linear fog on |z|, applied only when the scene has fog
// (a uniform branch); see fog/specialised.glsl for the compile-time form.
#include "common/fog_uniforms.glsl"
#include "common/feature_uniforms.glsl"
vec3 apply_fog(vec3 color, vec3 p_eye) {
    if (Features.Fog == 0)
        return color;
    float fogFactor = clamp((Fog.MaxDist - abs(p_eye.z)) / (Fog.MaxDist - Fog.MinDist), 0.0, 1.0);
    return mix(Fog.Color, color, fogFactor);
}
