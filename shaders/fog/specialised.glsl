// litbench-reference: fog=scene
// The lecture's linear fog on |z| when the scene has fog (FEATURE_FOG), and
// nothing at all when it has none.
#if FEATURE_FOG
#include "common/fog_uniforms.glsl"
#endif
vec3 apply_fog(vec3 color, vec3 p_eye) {
#if FEATURE_FOG
    float fogFactor = clamp((Fog.MaxDist - abs(p_eye.z)) / (Fog.MaxDist - Fog.MinDist), 0.0, 1.0);
    return mix(Fog.Color, color, fogFactor);
#else
    return color;
#endif
}
