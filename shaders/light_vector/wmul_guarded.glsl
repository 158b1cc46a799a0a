// The lecture's w-multiply light vector, guarded: a light exactly at the
// surface point (s = 0) gives a zero vector, not normalize(0).
#include "common/safe_normalize.glsl"
vec3 light_vector(vec4 light_eye, vec3 p_eye) {
    return safe_normalize(light_eye.xyz - p_eye * light_eye.w);
}
