// One-sided lighting: a back face is shaded with the normal facing away from
// the viewer, as the lecture's shaders do.
vec3 facing_normal(vec3 n) { return n; }
