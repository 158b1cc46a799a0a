// The lecture's normalize(n): undefined for a zero-length normal (NaN on
// llvmpipe and on many GPUs: 0 * inversesqrt(0)).
vec3 unit_normal(vec3 n) { return normalize(n); }
