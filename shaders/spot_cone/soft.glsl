// litbench-reference: spot=soft
// Soft edge: full strength inside the inner cone, a linear ramp in cosine to
// the cutoff, clamp((cosAng - cosOuter) / (cosInner - cosOuter), 0, 1).
// Differs from the hard cone by design.
float spot_scale(int i, float cosAng) {
    float edge = clamp((cosAng - spot_cos_cutoff(i)) / (spot_cos_inner(i) - spot_cos_cutoff(i)), 0.0, 1.0);
    return edge * pow(max(cosAng, 0.0), spot_exponent(i));
}
