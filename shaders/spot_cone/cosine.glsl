// litbench-reference: spot=hard
// The same cone without acos: compare cosAng against cos(Cutoff), computed
// once on the host (docs/shading.md, Formulas).
float spot_scale(int i, float cosAng) {
    if (cosAng > spot_cos_cutoff(i))
        return pow(cosAng, spot_exponent(i));
    return 0.0;
}
