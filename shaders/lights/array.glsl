// Lecture, "Multiple point lights": a uniform array `lights[i].Position/.La/.L`
// whose size is known at compile time, so the loop can be unrolled.
uniform struct LightInfo {
    vec4 Position;
    vec3 La;
    vec3 L;
    vec3 Attenuation;
} lights[LIGHT_ARRAY_SIZE];

int light_count() { return LIGHT_COUNT; }
vec4 light_position(int i) { return lights[i].Position; }
vec3 light_ambient(int i) { return lights[i].La; }
vec3 light_falloff(int i) { return lights[i].Attenuation; }
vec3 light_combine(int i, vec3 diffuse, vec3 specular) { return lights[i].L * (diffuse + specular); }
