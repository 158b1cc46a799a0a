// The slot accessors over a `lights[]` array of PackedLight, for the UBO and
// SSBO storages; spot lights are told apart by Attenuation.w == 2.
vec4 light_position(int i) { return lights[i].Position; }
vec3 light_ambient(int i) { return lights[i].La.xyz; }
vec3 light_falloff(int i) { return lights[i].Attenuation.xyz; }
vec3 light_combine(int i, vec3 diffuse, vec3 specular) { return lights[i].Ld.xyz * (diffuse + specular); }
bool light_is_spot(int i) { return lights[i].Attenuation.w == 2.0; }
vec3 spot_direction(int i) { return lights[i].SpotDirection.xyz; }
float spot_exponent(int i) { return lights[i].SpotDirection.w; }
float spot_cutoff(int i) { return lights[i].SpotCone.x; }
float spot_cos_cutoff(int i) { return lights[i].SpotCone.y; }
float spot_cos_inner(int i) { return lights[i].SpotCone.z; }
float light_range(int i) { return lights[i].SpotCone.w; }
