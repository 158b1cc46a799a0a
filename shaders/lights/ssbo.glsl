// Lights in a std430 shader storage block with a runtime length: any count
// without recompiling, read through the storage path.
#include "lights/packed_light.glsl"
layout(std430, binding = 0) readonly buffer LightBuffer {
    PackedLight lights[];
};
#include "lights/packed_accessors.glsl"

int light_count() { return lights.length(); }
