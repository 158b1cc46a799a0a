// Lecture, "Spotlight Implementation": SpotLightInfo with the cone's axis
// (Direction, eye space), angular Exponent and Cutoff (radians, 0..pi/2).
// CosCutoff and CosInner are computed once on the host for the cheaper forms.
uniform struct SpotLightInfo {
    vec3 Position;
    vec3 L;
    vec3 La;
    vec3 Direction;
    float Exponent;
    float Cutoff;
    float CosCutoff;
    float CosInner;
    vec3 Attenuation;
} Spot;

int light_count() { return 1; }
vec4 light_position(int i) { return vec4(Spot.Position, 1.0); }
vec3 light_ambient(int i) { return Spot.La; }
vec3 light_falloff(int i) { return Spot.Attenuation; }
vec3 light_combine(int i, vec3 diffuse, vec3 specular) { return Spot.L * (diffuse + specular); }
vec3 spot_direction(int i) { return normalize(Spot.Direction); }
float spot_exponent(int i) { return Spot.Exponent; }
float spot_cutoff(int i) { return Spot.Cutoff; }
float spot_cos_cutoff(int i) { return Spot.CosCutoff; }
float spot_cos_inner(int i) { return Spot.CosInner; }
