#include "measure/timer_calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include <fmt/core.h>

#include "gl/objects.hpp"
#include "program/program.hpp"
#include "target/render_target.hpp"

namespace litbench {
namespace {

using steady = std::chrono::steady_clock;

double seconds_since(steady::time_point start) { return std::chrono::duration<double>(steady::now() - start).count(); }

constexpr int max_iterations = 1 << 20;
constexpr double ramp_s = 1.0;

// A full-screen triangle whose fragment shader loops `iterations` times.
class CalibrationPass {
public:
    CalibrationPass(const DataPaths& paths, int width, int height)
        : program_({assemble_source(paths.shaders(), "present.vert", {}, {}), assemble_source(paths.shaders(), "calibration.frag", {}, {})}),
          target_(width, height),
          vertex_array_(generate<GlVertexArray>(glGenVertexArrays)) {}

    void set_iterations(int n) const { glProgramUniform1i(program_.id(), program_.uniform("Iterations").location, n); }
    void draw(int frames) const {
        target_.bind();
        glDisable(GL_DEPTH_TEST);
        glUseProgram(program_.id());
        glBindVertexArray(vertex_array_.id());
        for (int i = 0; i < frames; ++i) glDrawArrays(GL_TRIANGLES, 0, 3);
    }
    double fenced_frame_ns() const {
        glFinish();
        const auto start = steady::now();
        draw(1);
        glFinish();
        return seconds_since(start) * 1e9;
    }

private:
    ShaderProgram program_;
    RenderTarget target_;
    GlVertexArray vertex_array_;
};

}  // namespace

bool grew_with_cost(double wall_ns, double doubled_wall_ns) {
    constexpr double least_growth = 1.6, least_wall_ns = 1e6;
    return wall_ns >= least_wall_ns && doubled_wall_ns >= least_growth * wall_ns;
}

TimerCalibration calibrate_timer(const DataPaths& paths, int width, int height, double sample_target_s) {
    const auto start = steady::now();
    const CalibrationPass pass(paths, width, height);
    TimerCalibration out;
    int n = 8;
    pass.set_iterations(n);
    double wall = pass.fenced_frame_ns();
    while (n < max_iterations) {
        pass.set_iterations(2 * n);
        const double doubled = pass.fenced_frame_ns();
        n *= 2;
        const bool grew = grew_with_cost(wall, doubled);
        wall = doubled;
        if (grew) break;
    }
    out.iterations = n;
    out.frame_ns = wall;
    while (seconds_since(start) < ramp_s) pass.draw(1), glFinish();
    out.ramp_s = seconds_since(start);
    const int frames = std::max(1, static_cast<int>(std::ceil(sample_target_s * 1e9 / wall)));
    out.decision = decide_timer_mode(run_timer_trials([&](int f) { pass.draw(f); }, frames, 3));
    out.decision.reason += fmt::format("; on a pass GPU-bound by construction ({} iterations per pixel, {:.2f} ms a frame)", n, wall * 1e-6);
    return out;
}

TimerDecision group_clock(const TimerDecision& device, const std::vector<std::vector<TimerTrial>>& member_trials) {
    if (device.mode == TimerMode::wall) return device;
    for (const auto& trials : member_trials) {
        const double covered = agreement(trials, device.mode);
        if (!agrees(covered))
            return {.mode = TimerMode::wall,
                    .agreement = 1,
                    .reason = fmt::format("the device's timer ({}) covers {:.3f} of a member's frame; this group is timed on the wall clock",
                                          to_string(device.mode), covered)};
    }
    return device;
}

}  // namespace litbench
