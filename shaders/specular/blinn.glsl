// litbench-reference: specular=blinn
// Lecture, Blinn-Phong: h = normalize(v + s); Is = Ks * Ls * (h.n)^f.
float specular_term(vec3 s, vec3 n, vec3 v, float shininess) {
    vec3 h = normalize(v + s);
    return pow(max(dot(h, n), 0.0), shininess);
}
