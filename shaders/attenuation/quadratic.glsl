// litbench-reference: attenuation=quadratic
// Point-light falloff 1 / (Kc + Kl d + Kq d^2) (REFERENCE.md section 2);
// directional lights (w = 0) are never attenuated.
float attenuation(int i, vec3 p_eye) {
    vec4 position = light_position(i);
    if (position.w == 0.0)
        return 1.0;
    float d = length(position.xyz - p_eye);
    vec3 k = light_falloff(i);
    return 1.0 / (k.x + k.y * d + k.z * d * d);
}
