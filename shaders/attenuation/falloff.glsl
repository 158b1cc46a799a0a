// The point-light falloff both attenuation forms share: 1 / (Kc + Kl d + Kq d^2),
// with d the distance from the light to the fragment (returned in `d`).
float falloff(int i, vec3 p_eye, out float d) {
    d = length(light_position(i).xyz - p_eye);
    vec3 k = light_falloff(i);
    return 1.0 / (k.x + k.y * d + k.z * d * d);
}
