// Lecture: one light, `uniform struct LightInfo { vec4 Position; vec3 La; vec3 L; } Light;`
// with one intensity L for diffuse and specular (the lecture's optimisation).
// Attenuation (Kc, Kl, Kq) is read only by attenuating variants.
uniform struct LightInfo {
    vec4 Position;
    vec3 La;
    vec3 L;
    vec3 Attenuation;
} Light;

int light_count() { return 1; }
vec4 light_position(int i) { return Light.Position; }
vec3 light_ambient(int i) { return Light.La; }
vec3 light_falloff(int i) { return Light.Attenuation; }
vec3 light_combine(int i, vec3 diffuse, vec3 specular) { return Light.L * (diffuse + specular); }
