// litbench-reference: specular=phong
// Lecture, Phong: r = -s + 2(s.n)n (reflect); Is = Ks * Ls * (r.v)^f.
float specular_term(vec3 s, vec3 n, vec3 v, float shininess) {
    vec3 r = reflect(-s, n);
    return pow(max(dot(r, v), 0.0), shininess);
}
