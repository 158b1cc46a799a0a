// Lights in a std140 uniform block (vec3 would pad to 16 bytes, so all
// members are vec4), compile-time count.
#include "lights/packed_light.glsl"
layout(std140, binding = 0) uniform LightBlock {
    PackedLight lights[LIGHT_ARRAY_SIZE];
};

int light_count() { return LIGHT_COUNT; }
vec4 light_position(int i) { return lights[i].Position; }
vec3 light_ambient(int i) { return lights[i].La.xyz; }
vec3 light_falloff(int i) { return lights[i].Attenuation.xyz; }
vec3 light_combine(int i, vec3 diffuse, vec3 specular) { return lights[i].Ld.xyz * (diffuse + specular); }
