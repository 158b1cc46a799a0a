// Lights in a std430 shader storage block with a runtime length: any count
// without recompiling, read through the storage path.
#include "lights/packed_light.glsl"
layout(std430, binding = 0) readonly buffer LightBuffer {
    PackedLight lights[];
};

int light_count() { return lights.length(); }
vec4 light_position(int i) { return lights[i].Position; }
vec3 light_ambient(int i) { return lights[i].La.xyz; }
vec3 light_falloff(int i) { return lights[i].Attenuation.xyz; }
vec3 light_combine(int i, vec3 diffuse, vec3 specular) { return lights[i].Ld.xyz * (diffuse + specular); }
