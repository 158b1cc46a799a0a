// litbench-reference: fog=linear_z
// The lecture's linear fog with its divisor guarded: MinDist == MaxDist
// becomes a hard step after MaxDist instead of 0/0 (a fragment at MinDist
// stays clear, as it does whenever MinDist < MaxDist), and MinDist > MaxDist
// is read as that step too (docs/shading.md, Numerical pitfalls).
#include "common/fog_uniforms.glsl"
vec3 apply_fog(vec3 color, vec3 p_eye) {
    float dist = abs(p_eye.z);
    float span = Fog.MaxDist - Fog.MinDist;
    float fogFactor = span > 0.0 ? clamp((Fog.MaxDist - dist) / span, 0.0, 1.0) : (dist <= Fog.MaxDist ? 1.0 : 0.0);
    return mix(Fog.Color, color, fogFactor);
}
