// Lecture, "Multiple point lights": the uniform array lights[i].Position/.La/.L
// (one shared L for diffuse and specular) and its accessors. The including
// file defines LIGHTS_DECLARED (the array's size) and light_count().
uniform struct LightInfo {
    vec4 Position;
    vec3 La;
    vec3 L;
    vec3 Attenuation;
} lights[LIGHTS_DECLARED];

vec4 light_position(int i) { return lights[i].Position; }
vec3 light_ambient(int i) { return lights[i].La; }
vec3 light_falloff(int i) { return lights[i].Attenuation; }
vec3 light_combine(int i, vec3 diffuse, vec3 specular) { return lights[i].L * (diffuse + specular); }
