#pragma once
// Which bracketing makes GL_TIME_ELAPSED agree with the wall clock on this
// device. llvmpipe defers rasterisation to glFlush, so a plain query around
// the draws reports about 1/250 of the real time (docs/driver-behaviour.md);
// tiled GPUs defer the same way. A timer is only trusted after it agreed.
#include <functional>
#include <string>
#include <string_view>
#include <vector>

#include "core/name_table.hpp"

namespace litbench {

// Draws `frames` frames back to back into the bound target (no synchronisation).
using DrawFrames = std::function<void(int frames)>;

enum class TimerMode {
    plain,            // begin; draws; end
    flush,            // begin; draws; glFlush; end
    flush_each_frame,  // begin; (draw; glFlush) per frame; end
    wall,   // no usable timer: glFinish per batch, steady_clock
};

// Their names in results.json ("clock") and in messages.
inline constexpr NamedValue<TimerMode> timer_mode_names[] = {
    {TimerMode::plain, "gl-timer"},
    {TimerMode::flush, "gl-timer+flush"},
    {TimerMode::flush_each_frame, "gl-timer+flush-per-frame"},
    {TimerMode::wall, "wall-clock"},
};
inline const char* to_string(TimerMode mode) { return name_of(timer_mode_names, mode); }

struct TimerTrial {
    TimerMode mode;
    double gpu_ns;
    double wall_ns;  // the same batch, glFinish before and after
};

struct TimerDecision {
    TimerMode mode = TimerMode::wall;
    double agreement = 0;  // median gpu/wall of the chosen mode; 1 for wall
    std::string reason;
    std::vector<TimerTrial> trials;
};

// gpu/wall within [0.85, 1.10]: the query covers the batch (the wall clock
// also holds submission and the final glFinish round trip, so a little
// under 1 is expected; a timer that misses more than 15% of the frame is not
// timing the frame). The first agreeing mode in order plain, flush,
// flush_each_frame wins.
TimerDecision decide_timer_mode(const std::vector<TimerTrial>& trials);
// The median gpu/wall of the trials under `mode` (0 without any), and
// whether a gpu/wall ratio is within [0.85, 1.10].
double agreement(const std::vector<TimerTrial>& trials, TimerMode mode);
bool agrees(double gpu_over_wall);

// A case is CPU-bound under a GPU timer when submitting its frame (the draw
// calls alone) costs at least half of what the timer measured per frame: by
// the GL spec, GL_TIME_ELAPSED also counts the time the GPU waits for
// commands, so such a time is mostly the CPU's submission, not shader cost.
// Under the wall clock the question does not arise (submission is part of
// the frame either way).
bool is_cpu_bound(TimerMode mode, double submit_ns, double timed_ns_per_frame);

// What `clock` read for a batch of `case_id`'s frames, checked before it
// becomes a sample or a decision: a clock reads 0 or less only where its
// steps are coarser than the batch or it is broken (a driver that leaves
// GL_TIME_ELAPSED unfilled), and divided by that reading a ratio is
// infinite. Such a reading is a DeviceError naming the case, the clock and
// the reading, then `remedy`: what the batch was and what the user can try.
double checked_elapsed_ns(double elapsed_ns, TimerMode clock, std::string_view case_id, std::string_view remedy);

// Draws a batch the way `mode` brackets it (the caller begins and ends the query).
void draw_timed_batch(const DrawFrames& draw, int frames, TimerMode mode);

// One batch of `frames` frames fenced by glFinish before and after, bracketed
// by `query` under a GPU timer (gpu_ns 0 under the wall clock).
TimerTrial run_timer_trial(unsigned query, const DrawFrames& draw, int frames, TimerMode mode);

// `repeats` batches of `frames` frames per mode, each fenced by glFinish.
std::vector<TimerTrial> run_timer_trials(const DrawFrames& draw, int frames, int repeats,
                                         const std::vector<TimerMode>& modes = {TimerMode::plain, TimerMode::flush,
                                                                                TimerMode::flush_each_frame});

}  // namespace litbench
