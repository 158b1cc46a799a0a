// litbench-reference: fog=linear_radial
// Linear fog on the true distance to the eye, length(P), instead of |z|:
// no fog shift towards the screen edges when the camera turns.
#include "common/fog_uniforms.glsl"
vec3 apply_fog(vec3 color, vec3 p_eye) {
    float dist = length(p_eye);
    float fogFactor = clamp((Fog.MaxDist - dist) / (Fog.MaxDist - Fog.MinDist), 0.0, 1.0);
    return mix(Fog.Color, color, fogFactor);
}
