// litbench-reference: spot=hard
// Lecture: angle = acos(cosAng); if (angle < Spot.Cutoff) spotScale =
// pow(cosAng, Spot.Exponent). acos of a dot rounded above 1 is NaN, which
// fails the comparison: a dark pixel can appear on the cone's axis.
float spot_scale(int i, float cosAng) {
    float angle = acos(cosAng);
    if (angle < spot_cutoff(i))
        return pow(cosAng, spot_exponent(i));
    return 0.0;
}
