// litbench-reference: attenuation=quadratic
// Point-light falloff 1 / (Kc + Kl d + Kq d^2) (docs/shading.md, Formulas);
// directional lights (w = 0) are never attenuated.
#include "attenuation/falloff.glsl"
float attenuation(int i, vec3 p_eye) {
    if (light_position(i).w == 0.0)
        return 1.0;
    float d;
    return falloff(i, p_eye, d);
}
