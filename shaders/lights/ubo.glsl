// Lights in a std140 uniform block (vec3 would pad to 16 bytes, so all
// members are vec4), compile-time count.
#include "lights/packed_light.glsl"
layout(std140, binding = 0) uniform LightBlock {
    PackedLight lights[LIGHT_ARRAY_SIZE];
};
#include "lights/packed_accessors.glsl"

int light_count() { return LIGHT_COUNT; }
