// The uniform array at the device's maximum size with a uniform loop count:
// one program for every light count, at the price of a dynamic loop bound.
uniform int LightCount;
uniform struct LightInfo {
    vec4 Position;
    vec3 La;
    vec3 L;
    vec3 Attenuation;
} lights[MAX_LIGHTS];

int light_count() { return LightCount; }
vec4 light_position(int i) { return lights[i].Position; }
vec3 light_ambient(int i) { return lights[i].La; }
vec3 light_falloff(int i) { return lights[i].Attenuation; }
vec3 light_combine(int i, vec3 diffuse, vec3 specular) { return lights[i].L * (diffuse + specular); }
