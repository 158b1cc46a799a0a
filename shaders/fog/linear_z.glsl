// litbench-reference: fog=linear_z
// Lecture: f = (dmax - |z|) / (dmax - dmin), clamped; color = mix(Fog.Color, shade, f).
#include "common/fog_uniforms.glsl"
vec3 apply_fog(vec3 color, vec3 p_eye) {
    float dist = abs(p_eye.z);
    float fogFactor = clamp((Fog.MaxDist - dist) / (Fog.MaxDist - Fog.MinDist), 0.0, 1.0);
    return mix(Fog.Color, color, fogFactor);
}
