#include "measure/case_work.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <fmt/core.h>

#include "measure/statistics.hpp"
#include "measure/timer_calibration.hpp"

namespace litbench {
namespace {

constexpr int max_frames = 1 << 16;
constexpr double busy_batch_ns = 0.01e9;
constexpr double scaling_growth = 1.8;
constexpr int trials_per_check = 3;
constexpr double quarter_share = 0.25, least_pixel_scaling = 1.6;

std::vector<TimerTrial> trials_lasting(CaseProbe& probe, TimerMode mode, double batch_s) {
    const int frames = frames_lasting(probe, batch_s * 1e9);
    std::vector<TimerTrial> trials;
    for (int i = 0; i < trials_per_check; ++i) trials.push_back(probe.trial(frames, mode));
    for (TimerTrial& t : trials) t.gpu_ns /= frames, t.wall_ns /= frames;  // per frame; gpu/wall is unchanged
    return trials;
}

}  // namespace

double timed_ns(const TimerTrial& trial) { return trial.mode == TimerMode::wall ? trial.wall_ns : trial.gpu_ns; }

double keep_busy(const std::vector<CaseProbe*>& probes, double seconds) {
    if (probes.empty() || !(seconds > 0)) return 0;
    std::vector<int> frames(probes.size(), 1);
    double busy_ns = 0;
    for (std::size_t i = 0; busy_ns < seconds * 1e9; i = (i + 1) % probes.size()) {
        const double wall = std::max(1.0, probes[i]->trial(frames[i], TimerMode::wall).wall_ns);
        busy_ns += wall;
        if (wall < busy_batch_ns && frames[i] < max_frames) frames[i] *= 2;
    }
    return busy_ns * 1e-9;
}

int frames_lasting(CaseProbe& probe, double batch_ns) {
    int frames = 1;
    for (;;) {
        const double wall = std::max(1.0, probe.trial(frames, TimerMode::wall).wall_ns);
        if (wall >= batch_ns || frames >= max_frames) return frames;
        const double grow = std::clamp(std::ceil(batch_ns / wall), 2.0, 1024.0);
        frames = static_cast<int>(std::min<double>(max_frames, frames * grow));
    }
}

double timed_ns_per_frame(CaseProbe& probe, TimerMode mode, double batch_s) {
    // The batches last batch_s of wall time whatever --sample-ms says: no
    // option makes them longer.
    const std::string remedy = fmt::format("Its batches lasted {:g} ms of wall time each, so the clock is too coarse or broken on "
                                           "this device: "
                                           "try another EGL device (--device; `litbench info` lists them).",
                                           batch_s * 1e3);
    std::vector<double> per_frame;
    for (const TimerTrial& t : trials_lasting(probe, mode, batch_s))
        per_frame.push_back(checked_elapsed_ns(timed_ns(t), mode, probe.case_id(), remedy));
    return median(per_frame);
}

CaseWork raise_work_until_it_scales(CaseProbe& probe, TimerMode mode, const WorkSettings& settings) {
    CaseWork work;
    const auto step = [&](int draws) {
        probe.set_draws_per_frame(draws);
        work.steps.push_back({draws, timed_ns_per_frame(probe, mode, settings.check_batch_s)});
        return work.steps.back().timed_ns_per_frame;
    };
    double timed = step(1);
    for (int draws = 1; 2 * draws <= settings.max_draws_per_frame; draws *= 2) {
        const double doubled = step(2 * draws);
        if (doubled >= scaling_growth * timed) {
            work.draws_per_frame = draws;
            probe.set_draws_per_frame(draws);
            return work;
        }
        timed = doubled;
    }
    work.submission_bound = true;
    probe.set_draws_per_frame(1);
    return work;
}

double pixel_scaling(CaseProbe& probe, TimerMode mode, const WorkSettings& settings) {
    const double full = timed_ns_per_frame(probe, mode, settings.check_batch_s);
    probe.set_shaded_share(quarter_share);
    const double quarter = timed_ns_per_frame(probe, mode, settings.check_batch_s);
    probe.set_shaded_share(1);
    return full / quarter;
}

bool shading_bound(double scaling) { return scaling >= least_pixel_scaling; }

GroupPlan plan_group(const TimerDecision& device, const std::vector<CaseProbe*>& members, CaseProbe& anchor,
                     const WorkSettings& settings) {
    GroupPlan plan;
    std::vector<CaseProbe*> checked = members;
    checked.push_back(&anchor);
    keep_busy(checked, settings.warmup_s);
    std::vector<std::vector<TimerTrial>> trials;
    if (device.mode != TimerMode::wall)
        for (CaseProbe* probe : checked) trials.push_back(trials_lasting(*probe, device.mode, settings.check_batch_s));
    plan.clock = group_clock(device, trials);
    for (CaseProbe* probe : members) {
        plan.members.push_back(raise_work_until_it_scales(*probe, plan.clock.mode, settings));
        const CaseWork& work = plan.members.back();
        plan.submission_bound = plan.submission_bound || work.submission_bound;
        plan.draws_per_frame = std::max(plan.draws_per_frame, work.draws_per_frame);
    }
    for (std::size_t i = 0; i < members.size(); ++i) {
        members[i]->set_draws_per_frame(plan.draws_per_frame);
        plan.members[i].pixel_scaling = pixel_scaling(*members[i], plan.clock.mode, settings);
        plan.shading_bound = plan.shading_bound && shading_bound(plan.members[i].pixel_scaling);
    }
    return plan;
}

}  // namespace litbench
