// One light as seven vec4s: the same bytes under std140 and std430, so the
// host packs it once for UBOs and SSBOs (draw/light_upload.cpp, pack_lights).
struct PackedLight {
    vec4 Position;
    vec4 La;
    vec4 Ld;
    vec4 Ls;
    vec4 Attenuation;    // xyz: Kc, Kl, Kq; w: kind (0 directional, 1 point, 2 spot)
    vec4 SpotDirection;  // xyz: axis, w: exponent
    vec4 SpotCone;       // x: cutoff (rad), y: cos(cutoff), z: cos(inner), w: range of the windowed attenuation
};
