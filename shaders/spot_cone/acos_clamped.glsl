// litbench-reference: spot=hard
// The lecture's acos test, guarded: a dot product rounded just above 1 on the
// cone's axis is clamped before acos, so it cannot turn NaN and darken the
// centre pixel (docs/shading.md, Numerical pitfalls); and a cosine at or below 0, which a
// cutoff of pi/2 can let through, never reaches pow.
float spot_scale(int i, float cosAng) {
    float c = clamp(cosAng, -1.0, 1.0);
    if (acos(c) < spot_cutoff(i))
        return pow(max(c, 0.0), spot_exponent(i));
    return 0.0;
}
