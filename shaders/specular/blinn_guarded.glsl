// litbench-reference: specular=blinn
// Blinn-Phong with its traps guarded (docs/shading.md, Numerical pitfalls): pow(x, 0) is
// 1 for every x, pow(0, 0) included; h is normalised only when v + s is not
// zero (view opposite the light); pow of a base rounded below 0 is 0.
float specular_term(vec3 s, vec3 n, vec3 v, float shininess) {
    if (shininess <= 0.0)
        return 1.0;
    vec3 sum = v + s;
    float len2 = dot(sum, sum);
    if (len2 <= 1e-30)
        return 0.0;
    float base = max(dot(sum * inversesqrt(len2), n), 0.0);
    return base > 0.0 ? pow(base, shininess) : 0.0;
}
