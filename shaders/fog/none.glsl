// litbench-reference: fog=none
// No fog.
vec3 apply_fog(vec3 color, vec3 p_eye) { return color; }
