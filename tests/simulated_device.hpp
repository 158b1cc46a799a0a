#pragma once
// A fast GPU as the measurement decisions see it, for tests: no such device
// is on the machines the project runs on. A frame is the CPU's submission
// (per frame: instanced draws add GPU work, not draw calls) and the GPU's
// work (per scene draw, at the clock's current speed); the two overlap, so
// back-to-back frames take the longer of them. GL_TIME_ELAPSED counts the
// GPU's wait for commands too (so a CPU-bound case reads about its
// submission), in steps of the query resolution, over the share of the
// case's frame the timer covers. The wall time adds glFinish's round trip. The
// clock runs at `idle_speed` until the GPU has been busy for
// `boost_after_ns`. Each frame's GPU time jitters by 1% (seeded).
#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include "measure/case_probe.hpp"

namespace litbench::testing {

struct SimulatedDevice {
    double finish_latency_ns = 50e3;
    double query_resolution_ns = 1e3;
    double idle_speed = 1.0;
    double boost_after_ns = 0;
    // A threaded driver (Mesa's glthread, NVIDIA's threaded optimisations):
    // the calling thread only marshals the draw calls, the driver's thread
    // submits them; throughput is still bound by the real submission.
    bool threaded = false;
    double marshal_ns = 2e3;

    double busy_ns = 0;
    int timed_trials_unboosted = 0;  // GPU-timer trials taken before the clock boosted
    std::mt19937 random{1};

    bool boosted() const { return busy_ns >= boost_after_ns; }
    double speed() const { return boosted() ? 1.0 : idle_speed; }
};

class SimulatedCase final : public CaseProbe {
public:
    // The GPU's work of one scene draw: `gpu_ns_per_draw` over all pixels,
    // plus `vertex_ns_per_draw` whatever share of them is shaded.
    SimulatedCase(SimulatedDevice& device, double submit_ns_per_frame, double gpu_ns_per_draw, double vertex_ns_per_draw = 0)
        : device_(&device), submit_ns_(submit_ns_per_frame), gpu_ns_per_draw_(gpu_ns_per_draw), vertex_ns_per_draw_(vertex_ns_per_draw) {}

    double timer_covers = 1.0;  // an llvmpipe-like timer sees only part of this case's frame
    std::string id = "f/simulated@s";

    const std::string& case_id() const override { return id; }

    void set_draws_per_frame(int draws) override { draws_ = draws; }
    int draws_per_frame() const override { return draws_; }
    void set_shaded_share(double share) override { shaded_share_ = share; }

    TimerTrial trial(int frames, TimerMode mode) override {
        std::normal_distribution<double> jitter(1.0, 0.01);
        const double gpu = gpu_frame_ns() / device_->speed() * jitter(device_->random);
        const double batch = frames * std::max(submit_ns_, gpu) + std::min(submit_ns_, gpu);
        device_->busy_ns += frames * gpu;
        if (mode == TimerMode::wall) return {mode, 0, batch + device_->finish_latency_ns};
        if (!device_->boosted()) ++device_->timed_trials_unboosted;
        const double timed = std::round(batch * timer_covers / device_->query_resolution_ns) * device_->query_resolution_ns;
        return {mode, timed, batch + device_->finish_latency_ns};
    }

    // What a CPU clock around the draw calls reads: the marshalling alone under a threaded driver.
    double measured_submit_ns() const { return device_->threaded ? device_->marshal_ns : submit_ns_; }
    // The GPU's share of a back-to-back frame at the current draws per frame, at full clock.
    double gpu_share() const { return gpu_frame_ns() / std::max(submit_ns_, gpu_frame_ns()); }

private:
    double gpu_frame_ns() const { return draws_ * (vertex_ns_per_draw_ + shaded_share_ * gpu_ns_per_draw_); }

    SimulatedDevice* device_;
    double submit_ns_, gpu_ns_per_draw_, vertex_ns_per_draw_;
    int draws_ = 1;
    double shaded_share_ = 1;
};

}  // namespace litbench::testing
