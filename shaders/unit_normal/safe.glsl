// A zero-length normal stays zero, so only ambient light reaches it.
#include "common/safe_normalize.glsl"
vec3 unit_normal(vec3 n) { return safe_normalize(n); }
