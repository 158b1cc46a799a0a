#pragma once
// What the measurement decisions (measure/case_work.hpp) read from a case on
// a device, and nothing more: GL's implementation draws a CaseRenderer
// (measure/gl_case_probe.hpp); the tests' simulated device models a fast GPU
// (submission per draw, GPU cost per fragment, query resolution, glFinish
// latency, a clock that boosts after busy time, a threaded driver), which no
// machine the project has can show.
#include <string>

#include "measure/timer_mode.hpp"

namespace litbench {

class CaseProbe {
public:
    virtual ~CaseProbe() = default;
    // The case's id, for a message about its timings.
    virtual const std::string& case_id() const = 0;
    // How many times each mesh is drawn per frame (instanced, one draw call
    // each): the GPU's work grows with it, the CPU's submission does not.
    virtual void set_draws_per_frame(int draws) = 0;
    virtual int draws_per_frame() const = 0;
    // Shades about this share of the target's pixels (a centred scissor
    // rectangle; 1: all): the second size of the shading-bound check.
    virtual void set_shaded_share(double share) = 0;
    // `frames` frames back to back, fenced by glFinish before and after: the
    // timer's reading under `mode` (0 under the wall clock) and the wall time.
    // Nothing here reads the CPU time of the draw calls: under a threaded
    // driver it is the marshalling of them, not their submission.
    virtual TimerTrial trial(int frames, TimerMode mode) = 0;
};

}  // namespace litbench
