#include "measure/group_sampler.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <random>

#include "draw/render_case.hpp"
#include "measure/timer_query_ring.hpp"

namespace litbench {
namespace {

using steady = std::chrono::steady_clock;

double seconds_since(steady::time_point start) { return std::chrono::duration<double>(steady::now() - start).count(); }

constexpr double stable_within = 1.15;
constexpr double slow_frame_ns = 100e6;
constexpr std::size_t ring_size = 4;

struct Member {
    const CaseRenderer* renderer;
    StoppingRule rule;
    MemberSamples out;
    std::unique_ptr<TimerQueryRing> ring;
    bool active = true;
};

void add_sample(Member& m, double batch_ns) {
    m.out.measuring_s += batch_ns * 1e-9;
    m.out.decision = m.rule.add(batch_ns / m.out.frames_per_sample, m.out.measuring_s);
    if (m.out.decision.reason != StopReason::none) m.active = false;
}

void take_batch(Member& m, TimerMode mode) {
    if (mode == TimerMode::wall) {
        const auto start = steady::now();
        m.renderer->draw_batch(m.out.frames_per_sample);
        glFinish();
        add_sample(m, seconds_since(start) * 1e9);
        return;
    }
    m.ring->begin();
    draw_timed_batch([&](int frames) { m.renderer->draw_batch(frames); }, m.out.frames_per_sample, mode);
    m.ring->end();
}

void collect(Member& m) {
    for (const std::uint64_t ns : m.ring->poll())
        if (m.active) add_sample(m, static_cast<double>(ns));
}

}  // namespace

bool warmed_up(const std::vector<double>& frame_ns) {
    // A frame of 100 ms or more dwarfs first-use costs: two agreeing frames
    // suffice; faster frames need a third.
    const std::size_t needed = !frame_ns.empty() && frame_ns.front() >= slow_frame_ns ? 2 : 3;
    if (frame_ns.size() < needed) return false;
    const double fastest = *std::ranges::min_element(frame_ns);
    return frame_ns[frame_ns.size() - 1] <= stable_within * fastest && frame_ns[frame_ns.size() - 2] <= stable_within * fastest;
}

std::vector<double> warm_up(const CaseRenderer& renderer, const SamplingSettings& settings) {
    std::vector<double> frame_ns;
    const auto start = steady::now();
    while (!warmed_up(frame_ns) && static_cast<int>(frame_ns.size()) < settings.warmup_max_batches &&
           seconds_since(start) < settings.warmup_max_s) {
        glFinish();
        const auto t0 = steady::now();
        renderer.draw_batch(1);
        glFinish();
        frame_ns.push_back(seconds_since(t0) * 1e9);
    }
    return frame_ns;
}

GroupSamples sample_group(const std::vector<const CaseRenderer*>& renderers, TimerMode mode, const SamplingSettings& settings) {
    std::vector<Member> members;
    for (const CaseRenderer* r : renderers) {
        Member m{r, StoppingRule(settings.stopping), {}, mode == TimerMode::wall ? nullptr : std::make_unique<TimerQueryRing>(ring_size)};
        const auto warm_start = steady::now();
        const std::vector<double> warm = warm_up(*r, settings);
        m.out.warmup_s = seconds_since(warm_start);
        m.out.warmup_batches = static_cast<int>(warm.size());
        const double frame_ns = *std::ranges::min_element(warm);
        m.out.frames_per_sample = std::max(1, static_cast<int>(std::ceil(settings.sample_target_s * 1e9 / frame_ns)));
        members.push_back(std::move(m));
    }
    std::mt19937 shuffle(settings.seed);
    std::vector<std::size_t> order(members.size());
    glFinish();
    const auto start = steady::now();
    while (std::ranges::any_of(members, [](const Member& m) { return m.active; })) {
        for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
        std::shuffle(order.begin(), order.end(), shuffle);
        for (std::size_t i : order)
            if (members[i].active) take_batch(members[i], mode);
        if (mode != TimerMode::wall)
            for (Member& m : members) collect(m);
    }
    glFinish();
    GroupSamples out;
    out.wall_s = seconds_since(start);
    double busy = 0;
    for (Member& m : members) {
        if (m.ring) {
            m.ring->drain();  // batches taken after the member stopped
            m.out.query_stalls = m.ring->stalls();
        }
        m.out.ns_per_frame = m.rule.samples();
        m.out.noise_history = m.rule.noise_history();
        busy += m.out.measuring_s;
        out.members.push_back(std::move(m.out));
    }
    out.busy_fraction = out.wall_s > 0 ? busy / out.wall_s : 0;
    return out;
}

}  // namespace litbench
