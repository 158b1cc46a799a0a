// The shader clock's instrumented build (bench/draw/shader_clock.hpp) defines
// LITBENCH_SHADER_CLOCK and enables GL_ARB_shader_clock: the lighting code
// between LITBENCH_CLOCK_BEGIN and LITBENCH_CLOCK_END adds its clock ticks
// and one fragment to one of 1024 slots (spread so that no 32-bit slot
// overflows and fragments seldom contend). The measured build defines
// nothing and these expand to nothing.
#ifdef LITBENCH_SHADER_CLOCK
layout(std430, binding = 7) buffer LitbenchShaderClock {
    uint litbench_clock_ticks[1024];
    uint litbench_clock_fragments[1024];
};
#define LITBENCH_CLOCK_BEGIN uvec2 litbench_clock_start = clock2x32ARB();
#define LITBENCH_CLOCK_END                                                                 \
    {                                                                                      \
        uint litbench_ticks = clock2x32ARB().x - litbench_clock_start.x;                   \
        uint litbench_slot = (uint(gl_FragCoord.x) + 31u * uint(gl_FragCoord.y)) & 1023u;  \
        atomicAdd(litbench_clock_ticks[litbench_slot], litbench_ticks);                    \
        atomicAdd(litbench_clock_fragments[litbench_slot], 1u);                            \
    }
#else
#define LITBENCH_CLOCK_BEGIN
#define LITBENCH_CLOCK_END
#endif
