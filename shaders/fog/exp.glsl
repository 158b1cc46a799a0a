// litbench-reference: fog=exp
// Exponential fog on the distance to the eye: f = e^(-density * d).
#include "common/fog_uniforms.glsl"
vec3 apply_fog(vec3 color, vec3 p_eye) {
    float fogFactor = exp(-Fog.Density * length(p_eye));
    return mix(Fog.Color, color, fogFactor);
}
