// litbench-reference: attenuation=none
// No distance falloff: the lecture's point light keeps constant intensity.
float attenuation(int i, vec3 p_eye) { return 1.0; }
