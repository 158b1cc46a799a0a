// litbench-reference: sides=two
// Two-sided lighting: a back face is shaded with its normal flipped towards
// the viewer, so the inside of an open mesh is lit like its outside.
vec3 facing_normal(vec3 n) { return gl_FrontFacing ? n : -n; }
