// The lecture's uniform array with its size known at compile time
// (LIGHT_COUNT is a #define), so the loop can be unrolled.
#define LIGHTS_DECLARED LIGHT_ARRAY_SIZE
#include "lights/uniform_array.glsl"

int light_count() { return LIGHT_COUNT; }
