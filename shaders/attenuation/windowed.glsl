// litbench-reference: attenuation=windowed
// 1 / (Kc + Kl d + Kq d^2), faded to exactly zero at the light's range (where
// the falloff reaches 1/256) by the window clamp(1 - (d/range)^4, 0, 1)^2, as
// real-time engines do so that lights can be culled by distance without a
// seam. Reads light_range(i): PackedLight storages only.
#include "attenuation/falloff.glsl"
float attenuation(int i, vec3 p_eye) {
    if (light_position(i).w == 0.0)
        return 1.0;
    float d;
    float f = falloff(i, p_eye, d);
    float x = d / light_range(i);
    float window = clamp(1.0 - x * x * x * x, 0.0, 1.0);
    return f * window * window;
}
