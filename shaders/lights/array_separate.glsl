// The lecture's unoptimised form: separate diffuse and specular intensities
// (`lights[0].Ld`, `lights[0].Ls`), one more multiply per light than shared L.
uniform struct LightInfo {
    vec4 Position;
    vec3 La;
    vec3 Ld;
    vec3 Ls;
    vec3 Attenuation;
} lights[LIGHT_ARRAY_SIZE];

int light_count() { return LIGHT_COUNT; }
vec4 light_position(int i) { return lights[i].Position; }
vec3 light_ambient(int i) { return lights[i].La; }
vec3 light_falloff(int i) { return lights[i].Attenuation; }
vec3 light_combine(int i, vec3 diffuse, vec3 specular) { return lights[i].Ld * diffuse + lights[i].Ls * specular; }
