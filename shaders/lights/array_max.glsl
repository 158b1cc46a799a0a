// The uniform array declared at the device's maximum size with a uniform loop
// count: one program for every light count, at the price of a dynamic bound.
#define LIGHTS_DECLARED MAX_LIGHTS
#include "lights/uniform_array.glsl"
uniform int LightCount;

int light_count() { return LightCount; }
