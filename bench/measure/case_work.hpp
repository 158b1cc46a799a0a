#pragma once
// The decisions that keep a fast GPU's numbers honest, made on CaseProbes so
// that tests make them on a simulated device (tests/simulated_device.hpp):
// - the GPU kept busy for a time before a group is checked or sampled, so
//   that its clocks have ramped up (a few fenced frames are microseconds of
//   work on a GPU, and its clocks drop while litbench scores and compiles);
// - the group's clock checked on trial batches long enough that glFinish's
//   round trip is small against them;
// - each case's work per frame raised until its timed frame scales with the
//   work, or the case marked submission-bound: where the CPU's submission
//   sets the time, variants look alike by construction (glmark2's shading
//   scenes on fast GPUs, within 3% of one another).
// The anchor is one more case: it is checked with every group and its work
// is raised like a member's, once per run.
#include <vector>

#include "measure/case_probe.hpp"

namespace litbench {

struct WorkSettings {
    // Trial batches of the clock check and the work ladder last at least
    // this long. The wall clock also holds glFinish's round trip (tens to
    // hundreds of microseconds on a discrete GPU) and the first frame's
    // submission: against 1 ms batches that read gpu/wall under 0.85 and
    // sent cheap groups to the wall clock; against 10 ms, 2 to 3% at most.
    double check_batch_s = 0.01;
    // The GPU kept busy before a group's check and before each visit's
    // sampling. GPUs raise clocks after tens to hundreds of milliseconds of
    // load; 0 on a software renderer, whose "GPU" is the CPU the run keeps busy anyway.
    double warmup_s = 0.2;
    int max_draws_per_frame = 256;
};

// What a trial timed: the timer's reading, or the wall time under the wall clock.
double timed_ns(const TimerTrial& trial);

// Draws the probes' frames in turn, as unfenced batches of growing size,
// until `seconds` of wall time have passed on them. Returns the seconds spent.
double keep_busy(const std::vector<CaseProbe*>& probes, double seconds);

// The frames a batch needs to last `batch_ns` of wall time, found by trials
// (one fenced frame is mostly latency on a GPU, so it cannot tell).
int frames_lasting(CaseProbe& probe, double batch_ns);

// Three trials of a batch lasting `batch_s` under `mode`: the median timed ns per frame.
double timed_ns_per_frame(CaseProbe& probe, TimerMode mode, double batch_s);

struct WorkStep {
    int draws = 1;
    double timed_ns_per_frame = 0;
};
struct CaseWork {
    int draws_per_frame = 1;
    bool submission_bound = false;  // no draws per frame up to the cap made the time scale
    std::vector<WorkStep> steps;    // the ladder climbed: the calibration facts
    // The timed frame over the same frame shading a quarter of its pixels
    // (at the group's draws per frame): about 4 where per-pixel work sets the
    // time, about 1 where vertices, submission or other fixed costs do; 0: not checked.
    double pixel_scaling = 0;
};

// Draws per frame doubled from 1 until doubling them once more makes the
// timed frame at least 1.8 times as long: the GPU's work, not the CPU's
// submission, then sets the time (the submission's share is at most about a
// quarter). None up to the cap: submission-bound, at one draw per frame.
CaseWork raise_work_until_it_scales(CaseProbe& probe, TimerMode mode, const WorkSettings& settings);

// CaseWork::pixel_scaling, measured; and whether it says the case is
// shading-bound: at least 1.6, so per-pixel work is at least the fixed costs.
double pixel_scaling(CaseProbe& probe, TimerMode mode, const WorkSettings& settings);
bool shading_bound(double pixel_scaling);

struct GroupPlan {
    TimerDecision clock;
    int draws_per_frame = 1;        // the largest any member needs: the same for all, so ratios compare
    bool submission_bound = false;  // some member's time never scaled with its work
    bool shading_bound = true;      // every member's time scales with the pixels it shades
    std::vector<CaseWork> members;
};

// A group's first visit on a hardware device: keep it busy, check that the
// device's timer covers every member's frame and the anchor's (at the
// anchor's own draws per frame), then raise each member's work on the clock
// chosen, and check at the group's draws per frame whether each member's
// time scales with the pixels it shades.
GroupPlan plan_group(const TimerDecision& device, const std::vector<CaseProbe*>& members, CaseProbe& anchor,
                     const WorkSettings& settings);

}  // namespace litbench
