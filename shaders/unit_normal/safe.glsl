// Safe normalize (REFERENCE.md section 7): a zero-length normal has no
// direction and stays zero, so only ambient light reaches it. Bit-identical
// to normalize() for every other normal.
vec3 unit_normal(vec3 n) { return dot(n, n) > 0.0 ? normalize(n) : vec3(0.0); }
