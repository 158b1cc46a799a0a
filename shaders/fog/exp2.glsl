// litbench-reference: fog=exp2
// Exponential-squared fog: f = e^(-(density * d)^2), a clearer near field.
#include "common/fog_uniforms.glsl"
vec3 apply_fog(vec3 color, vec3 p_eye) {
    float dd = Fog.Density * length(p_eye);
    float fogFactor = exp(-dd * dd);
    return mix(Fog.Color, color, fogFactor);
}
