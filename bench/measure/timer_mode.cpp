#include "measure/timer_mode.hpp"

#include <algorithm>
#include <chrono>

#include <fmt/core.h>

#include "core/error.hpp"
#include "gl/objects.hpp"
#include "measure/statistics.hpp"

namespace litbench {
namespace {

constexpr double agree_low = 0.85, agree_high = 1.10;
constexpr TimerMode timed_modes[] = {TimerMode::plain, TimerMode::flush, TimerMode::flush_each_frame};

}  // namespace

double agreement(const std::vector<TimerTrial>& trials, TimerMode mode) {
    std::vector<double> ratios;
    for (const auto& t : trials)
        if (t.mode == mode && t.wall_ns > 0) ratios.push_back(t.gpu_ns / t.wall_ns);
    return ratios.empty() ? 0 : median(ratios);
}

bool agrees(double gpu_over_wall) { return gpu_over_wall >= agree_low && gpu_over_wall <= agree_high; }

TimerDecision decide_timer_mode(const std::vector<TimerTrial>& trials) {
    TimerDecision d;
    d.trials = trials;
    std::string seen;
    for (TimerMode mode : timed_modes) {
        const double ratio = agreement(trials, mode);
        seen += fmt::format(" {} {:.3f};", to_string(mode), ratio);
        if (agrees(ratio)) {
            d.mode = mode;
            d.agreement = ratio;
            d.reason = fmt::format("gpu/wall {:.3f} within [{}, {}]", ratio, agree_low, agree_high);
            return d;
        }
    }
    d.mode = TimerMode::wall;
    d.agreement = 1;
    d.reason = fmt::format("no timer bracketing agrees with the wall clock (gpu/wall:{}); CPU wall time is primary", seen);
    return d;
}

bool is_cpu_bound(TimerMode mode, double submit_ns, double timed_ns_per_frame) {
    constexpr double submission_share = 0.5;
    return mode != TimerMode::wall && submit_ns >= submission_share * timed_ns_per_frame;
}

double checked_elapsed_ns(double elapsed_ns, TimerMode clock, std::string_view case_id, std::string_view remedy) {
    if (elapsed_ns > 0) return elapsed_ns;
    throw DeviceError(fmt::format("timer failure on {}: the {} clock read {:g} ns. A clock reads 0 or less only where its steps "
                                  "are coarser than the batch it times or it is broken, and divided by that reading the case's "
                                  "ratios would be infinite. {}",
                                  case_id, to_string(clock), elapsed_ns, remedy));
}

void draw_timed_batch(const DrawFrames& draw, int frames, TimerMode mode) {
    if (mode != TimerMode::flush_each_frame) {
        draw(frames);
        if (mode == TimerMode::flush) glFlush();
        return;
    }
    for (int i = 0; i < frames; ++i) {
        draw(1);
        glFlush();
    }
}

TimerTrial run_timer_trial(GLuint query, const DrawFrames& draw, int frames, TimerMode mode) {
    using clock = std::chrono::steady_clock;
    glFinish();
    const auto start = clock::now();
    if (mode != TimerMode::wall) glBeginQuery(GL_TIME_ELAPSED, query);
    draw_timed_batch(draw, frames, mode);
    if (mode != TimerMode::wall) glEndQuery(GL_TIME_ELAPSED);
    glFinish();
    const double wall = std::chrono::duration<double, std::nano>(clock::now() - start).count();
    GLuint64 ns = 0;
    if (mode != TimerMode::wall) glGetQueryObjectui64v(query, GL_QUERY_RESULT, &ns);
    return {mode, static_cast<double>(ns), wall};
}

std::vector<TimerTrial> run_timer_trials(const DrawFrames& draw, int frames, int repeats, const std::vector<TimerMode>& modes) {
    std::vector<TimerTrial> trials;
    const GlQuery query = generate<GlQuery>(glGenQueries);
    // llvmpipe's first query on a fresh context reports garbage: spend it untimed.
    glBeginQuery(GL_TIME_ELAPSED, query.id());
    draw(1);
    glEndQuery(GL_TIME_ELAPSED);
    GLuint64 discarded = 0;
    glGetQueryObjectui64v(query.id(), GL_QUERY_RESULT, &discarded);
    for (int r = 0; r < repeats; ++r)
        for (TimerMode mode : modes) trials.push_back(run_timer_trial(query.id(), draw, frames, mode));
    return trials;
}

}  // namespace litbench
