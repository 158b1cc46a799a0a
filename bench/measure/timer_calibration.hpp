#pragma once
// Which clock to trust, decided twice. Per device, once per run: on a
// full-screen pass whose per-pixel cost is doubled until its wall time grows
// with it (GPU-bound by construction, so the GPU never waits for commands),
// after keeping the device busy for a second so its clocks ramp up. Per
// group, on its first visit: the device's timer must also cover each
// member's own frame (llvmpipe's covers only its rasteriser threads, not the
// vertex work on the calling thread; docs/driver-behaviour.md), else the
// group is timed on the wall clock (measure/case_work.hpp makes the trials
// and raises the work of a member whose time does not scale with it).
#include <string>
#include <vector>

#include "measure/timer_mode.hpp"
#include "spec/catalogue.hpp"

namespace litbench {

struct TimerCalibration {
    TimerDecision decision;
    int iterations = 0;   // per pixel, where the pass's wall time grew with its cost
    double frame_ns = 0;  // one fenced calibration frame at that cost
    double ramp_s = 0;    // the device kept busy before the trials
};

TimerCalibration calibrate_timer(const DataPaths& paths, int width, int height, double sample_target_s);

// Doubling the pass's cost made its wall time grow like a GPU-bound pass
// does (at least 1.6 times, from at least 1 ms), not like a pass whose time
// is submission and latency.
bool grew_with_cost(double wall_ns, double doubled_wall_ns);

// The group's clock: the device's timer when it agrees with the wall clock on
// every member's own trials (gpu/wall within [0.85, 1.10]), else the wall clock.
TimerDecision group_clock(const TimerDecision& device, const std::vector<std::vector<TimerTrial>>& member_trials);

}  // namespace litbench
