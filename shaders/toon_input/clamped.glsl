// Guarded toon input: sDotN clamped just below 1, so a normal facing the light
// exactly cannot reach a (levels+1)-th band (docs/shading.md, Numerical pitfalls).
float toon_input(float s_dot_n) { return clamp(s_dot_n, 0.0, 0.99999994); }
