#include "measure/group_sampler.hpp"

#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <memory>
#include <numeric>
#include <random>
#include <utility>

#include <fmt/core.h>

#include "draw/render_case.hpp"
#include "measure/statistics.hpp"
#include "measure/timer_query_ring.hpp"

namespace litbench {
namespace {

using steady = std::chrono::steady_clock;

double seconds_since(steady::time_point start) { return std::chrono::duration<double>(steady::now() - start).count(); }

constexpr double stable_within = 1.15;
constexpr std::size_t ring_size = 4;

// One member during one visit: its id, its renderer, its pending timer
// queries, and the values its steering statistic has seen.
struct VisitMember {
    const std::string* id;
    const CaseRenderer* renderer;
    MemberSamples* out;
    std::unique_ptr<TimerQueryRing> ring;
    SortedSamples* pooled;  // the steering statistic over every visit so far
    SortedSamples visit_values;  // the same, this visit only
    double visit_measuring_s = 0;
};

// What a visit's samples are taken on: a sample's clock and visit, and the
// settings that sized its batch, for the message of a clock that failed.
struct VisitClock {
    TimerMode mode;
    int visit;
    const SamplingSettings* settings;
};

void add_sample(VisitMember& m, double read_ns, const VisitClock& clock) {
    const double batch_ns = checked_batch_ns(read_ns, clock.mode, *m.id, m.out->frames_per_sample, *clock.settings);
    m.out->ns_per_frame.push_back(batch_ns / m.out->frames_per_sample);
    m.out->visit_of.push_back(clock.visit);
    m.out->measuring_s += batch_ns * 1e-9;
    m.visit_measuring_s += batch_ns * 1e-9;
}

void take_batch(VisitMember& m, const VisitClock& clock) {
    if (clock.mode == TimerMode::wall) {
        const auto start = steady::now();
        m.renderer->draw_batch(m.out->frames_per_sample);
        glFinish();
        add_sample(m, seconds_since(start) * 1e9, clock);
        return;
    }
    m.ring->begin();
    draw_timed_batch([&](int frames) { m.renderer->draw_batch(frames); }, m.out->frames_per_sample, clock.mode);
    m.ring->end();
}

void collect(VisitMember& m, const VisitClock& clock, bool wait) {
    if (!m.ring) return;
    for (const std::uint64_t ns : wait ? m.ring->drain() : m.ring->poll()) add_sample(m, static_cast<double>(ns), clock);
}

}  // namespace

StoppingSettings visit_stopping(const SamplingSettings& settings) {
    const auto visits = static_cast<double>(std::max(1, settings.visits));
    const StoppingSettings& s = settings.stopping;
    return {.max_noise = s.max_noise * std::sqrt(visits),
            .min_samples = std::max(median_ci_min_samples(),
                                    static_cast<std::size_t>(std::ceil(static_cast<double>(s.min_samples) / visits))),
            .timeout_s = s.timeout_s / visits};
}

double checked_batch_ns(double batch_ns, TimerMode mode, const std::string& case_id, int frames, const SamplingSettings& settings) {
    const double sample_ms = settings.sample_target_s * 1e3;
    return checked_elapsed_ns(batch_ns, mode, case_id,
                              fmt::format("Its batch was {} frames, sized to --sample-ms {:g}: try longer samples "
                                          "(--sample-ms {:g}) or another EGL device (--device; `litbench info` lists them).",
                                          frames, sample_ms, 10 * sample_ms));
}

double block_ratio(double member_first, double member_second, double reference_first, double reference_second) {
    return std::min(member_first, member_second) / std::min(reference_first, reference_second);
}

BlockRatios block_ratios(const MemberSamples& member, const MemberSamples& reference) {
    assert(member.ns_per_frame.size() == reference.ns_per_frame.size());
    BlockRatios out;
    const auto& a = member.ns_per_frame;
    const auto& b = reference.ns_per_frame;
    for (std::size_t i = 0; i + 1 < a.size();) {
        if (member.visit_of[i] != member.visit_of[i + 1]) {  // an odd round closes a visit
            ++i;
            continue;
        }
        out.ratios.push_back(block_ratio(a[i], a[i + 1], b[i], b[i + 1]));
        out.visit_of.push_back(member.visit_of[i]);
        i += 2;
    }
    return out;
}

GroupSampler::GroupSampler(Layout layout, SamplingSettings settings)
    : member_ids_(std::move(layout.member_ids)), compared_(member_ids_.size()), baseline_(layout.baseline), settings_(settings) {
    assert(compared_ >= 1 && baseline_ < compared_);
    member_ids_.push_back(std::move(layout.anchor_id));
    samples_.members.resize(member_ids_.size());
    pooled_.resize(member_ids_.size());
}

void GroupSampler::visit(const std::vector<const CaseRenderer*>& renderers, TimerMode mode) {
    assert(renderers.size() == samples_.members.size());
    const int visit = visits_done();
    // Later visits do not warm up: their renderers are new, but the programs'
    // first-use costs were paid in the first visit, and the caller's first
    // frame on the fresh buffers and targets faulted them in.
    if (visit == 0) calibrate(renderers);
    const VisitClock clock{mode, visit, &settings_};
    std::vector<VisitMember> members;
    for (std::size_t i = 0; i < renderers.size(); ++i)
        members.push_back({&member_ids_[i], renderers[i], &samples_.members[i],
                           mode == TimerMode::wall ? nullptr : std::make_unique<TimerQueryRing>(ring_size), &pooled_[i], {}, 0});
    const std::size_t visit_start = samples_.members.front().ns_per_frame.size();
    StoppingRule rule(visit_stopping(settings_));
    std::mt19937 shuffle(settings_.seed * 2654435761u + static_cast<std::uint32_t>(visit));
    std::vector<std::size_t> order(members.size());
    std::iota(order.begin(), order.end(), 0);
    const auto complete_rounds = [&] {
        std::size_t n = SIZE_MAX;
        for (const auto& m : members) n = std::min(n, m.out->ns_per_frame.size() - visit_start);
        return n;
    };
    std::size_t blocks = 0;
    StopDecision decision;
    glFinish();
    while (decision.reason == StopReason::none) {
        std::shuffle(order.begin(), order.end(), shuffle);
        for (std::size_t i : order) take_batch(members[i], clock);
        for (auto i = order.rbegin(); i != order.rend(); ++i) take_batch(members[*i], clock);
        for (VisitMember& m : members) collect(m, clock, false);
        while (decision.reason == StopReason::none && complete_rounds() >= 2 * (blocks + 1)) {
            const std::size_t first = visit_start + 2 * blocks++;
            double group_noise = 0, measuring_s = 0;
            for (std::size_t i = 0; i < members.size(); ++i) {
                VisitMember& m = members[i];
                for (const double value : steering_values(i, first)) {
                    m.visit_values.add(value);
                    m.pooled->add(value);
                }
                m.out->noise_history.emplace_back(m.out->measuring_s, m.pooled->noise());
                if (i >= compared_) continue;
                if (compared_ == 1 || i != baseline_) group_noise = std::max(group_noise, m.visit_values.noise());
                measuring_s += m.visit_measuring_s / static_cast<double>(compared_);
            }
            decision = rule.add_noise(group_noise, measuring_s);
        }
    }
    for (VisitMember& m : members) {
        collect(m, clock, true);  // batches still in flight belong to this visit
        if (m.ring) m.out->query_stalls += m.ring->stalls();
    }
    glFinish();
    // Every member keeps the same rounds, so that rounds stay paired.
    const std::size_t rounds = visit_start + complete_rounds();
    for (VisitMember& m : members) {
        m.out->ns_per_frame.resize(rounds);
        m.out->visit_of.resize(rounds);
    }
    samples_.visit_decisions.push_back(decision);
}

// Warms every member up, then gives them all one batch size: on a driver
// that overlaps consecutive frames (llvmpipe bins the next frame while its
// threads rasterise the last), a batch of two frames costs less per frame
// than a batch of one, so members batched differently differ by that alone
// (byte-identical copies at 1 and 2 frames a batch came out 6% to 12% apart).
void GroupSampler::calibrate(const std::vector<const CaseRenderer*>& renderers) {
    std::vector<double> fastest;
    for (std::size_t i = 0; i < renderers.size(); ++i) {
        MemberSamples& out = samples_.members[i];
        const auto start = steady::now();
        const std::vector<double> warm = warm_up(*renderers[i], settings_);
        out.warmup_s += seconds_since(start);
        out.warmup_batches += static_cast<int>(warm.size());
        if (i < compared_ && !warm.empty()) fastest.push_back(*std::ranges::min_element(warm));
    }
    // Caps of zero (a library caller's; the CLI refuses them) warm nothing: one frame a batch.
    const int frames = fastest.empty() ? 1 : frames_per_batch(settings_.sample_target_s * 1e9, median(fastest));
    for (MemberSamples& m : samples_.members) m.frames_per_sample = frames;
}

int frames_per_batch(double target_ns, double frame_ns) {
    // A power of two, so that a frame time drifting near the boundary between
    // runs seldom changes the batch size (compare refuses verdicts across
    // different batch sizes).
    int frames = 1;
    while (frames < (1 << 20) && frames * frame_ns * std::sqrt(2.0) < target_ns) frames *= 2;
    return frames;
}

// What steers member i in the block starting at round `first`: its ratio to
// the baseline, or for the baseline of a group (and the anchor) its two batch times.
std::vector<double> GroupSampler::steering_values(std::size_t i, std::size_t first) const {
    const auto& x = samples_.members[i].ns_per_frame;
    if (compared_ == 1 || i == baseline_ || i >= compared_) return {x[first], x[first + 1]};
    const auto& b = samples_.members[baseline_].ns_per_frame;
    return {block_ratio(x[first], x[first + 1], b[first], b[first + 1])};
}

bool warmed_up(const std::vector<double>& frame_ns) {
    // Two agreeing frames: the caller drew one before (its compile and first
    // touch of the buffers), and later visits, with no warm-up at all, agree
    // with the first (A/A copies measured across visits show no offset).
    if (frame_ns.size() < 2) return false;
    const double fastest = *std::ranges::min_element(frame_ns);
    return frame_ns[frame_ns.size() - 1] <= stable_within * fastest && frame_ns[frame_ns.size() - 2] <= stable_within * fastest;
}

namespace {

double fenced_frame_ns(const CaseRenderer& renderer) {
    glFinish();
    const auto start = steady::now();
    renderer.draw_batch(1);
    glFinish();
    return seconds_since(start) * 1e9;
}

}  // namespace

std::vector<double> warm_up(const CaseRenderer& renderer, const SamplingSettings& settings) {
    std::vector<double> frame_ns;
    const double max_s = std::min(settings.warmup_max_s, visit_stopping(settings).timeout_s / 4);
    const auto start = steady::now();
    while (!warmed_up(frame_ns) && static_cast<int>(frame_ns.size()) < settings.warmup_max_batches && seconds_since(start) < max_s)
        frame_ns.push_back(fenced_frame_ns(renderer));
    return frame_ns;
}

}  // namespace litbench
