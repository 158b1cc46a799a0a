// litbench-reference: specular=blinn4
// Blinn-Phong with the exponent scaled by 4: a highlight about the size of
// Phong's with exponent f (docs/shading.md, Formulas).
float specular_term(vec3 s, vec3 n, vec3 v, float shininess) {
    vec3 h = normalize(v + s);
    return pow(max(dot(h, n), 0.0), 4.0 * shininess);
}
