// Safe normalize (docs/shading.md, Numerical pitfalls): a zero vector has no direction
// and stays zero, so every dot product with it is 0. Bit-identical to
// normalize() for every other vector.
vec3 safe_normalize(vec3 v) { return dot(v, v) > 0.0 ? normalize(v) : vec3(0.0); }
