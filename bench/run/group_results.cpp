// A finished group's results: its numbers per member (case_result_of.hpp),
// Google Benchmark's times, the counting frame, the score against the
// reference and the images.
#include <algorithm>
#include <chrono>
#include <ctime>
#include <future>

#include <fmt/chrono.h>
#include <fmt/core.h>

#include "compare/evidence.hpp"
#include "core/file_stem.hpp"
#include "core/parallel.hpp"
#include "measure/cpu_clock.hpp"
#include "measure/statistics.hpp"
#include "reference/reference_cache.hpp"
#include "run/case_result_of.hpp"
#include "run/sweep_group.hpp"

namespace litbench {
namespace {

using steady = std::chrono::steady_clock;

double seconds_since(steady::time_point start) { return std::chrono::duration<double>(steady::now() - start).count(); }

std::string now_iso8601() {
    const std::time_t t = std::time(nullptr);
    return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(t));
}

// What a member is and how its group measured it, before its numbers.
CaseResult described(const GroupMember& m, const std::string& group, const std::string& baseline, const GroupPlan& plan, int visits) {
    CaseResult r;
    r.id = m.sweep_case.id;
    r.variant = m.sweep_case.variant->id + (m.aa_copy ? "~aa" : "");
    r.family = m.sweep_case.variant->family;
    r.scene = m.prepared->request.scene;
    r.group = group;
    r.baseline = baseline;
    r.axes = m.sweep_case.axes;
    r.width = m.prepared->request.width;
    r.height = m.prepared->request.height;
    r.clock = plan.clock.mode;
    r.draws_per_frame = plan.draws_per_frame;
    r.compile_s = m.compile_s;
    r.measured_at = now_iso8601();
    r.visits = visits;
    r.source_hash = source_hash(m.prepared->sources);
    r.aa_copy = m.aa_copy;
    return r;
}

// The members from now on draw into one RGBA32F target of their size.
void draw_into_float(std::vector<GroupMember>& members) {
    const RenderCase& size = members.front().prepared->request;
    const auto target = std::make_shared<const RenderTarget>(size.width, size.height);
    for (GroupMember& m : members) m.renderer->set_target(target);
}

}  // namespace

// Each member's frame scored against the float64 reference on every core,
// and kept when its images are to be written. An A/A copy's images would be
// its baseline's, byte for byte: it writes none.
std::vector<SweepRunner::CaseImages> SweepRunner::score_images(const Group& group, std::vector<CaseResult>& out,
                                                               std::vector<Image> frames) {
    const auto start = steady::now();
    std::vector<CaseImages> images;
    for (std::size_t i = 0; i < out.size(); ++i) {
        const GroupMember& m = group.members[i];
        images.push_back({.id = out[i].id, .image = std::move(frames[i])});
        if (settings_.reference) images.back().reference = &references_->reference(*m.prepared);
    }
    run_in_parallel(images.size(), [&](std::size_t i) {
        if (!images[i].reference) return;
        const ReferenceError e = reference_error(images[i].image, *images[i].reference);
        CaseResult& r = out[i];
        r.reference = ReferenceScore{.max_abs = e.max_abs, .p99_abs = e.p99_abs, .mean_abs = e.mean_abs, .psnr_db = e.psnr_db};
    });
    accounting_.reference_s += seconds_since(start);
    std::vector<CaseImages> to_write;
    if (!settings_.images.empty())
        for (std::size_t i = 0; i < images.size(); ++i)
            if (!group.members[i].aa_copy) to_write.push_back(std::move(images[i]));
    return to_write;
}

// The next visit's allocations and compiles keep one core busy (llvmpipe
// compiles on the calling thread), so the images are written meanwhile, and
// waited for before anything is timed again.
void SweepRunner::start_writing(std::vector<CaseImages> cases) {
    wait_for_images();
    if (cases.empty()) return;
    images_in_flight_ = std::async(std::launch::async, [folder = settings_.images, cases = std::move(cases)] {
        // The reference is double; the heatmap compares in float, which is
        // far finer than the 8-bit colour map can show.
        run_in_parallel(cases.size() * 2, [&](std::size_t i) {
            const CaseImages& c = cases[i / 2];
            const std::string stem = case_file_stem(c.id);
            if (i % 2 == 0) write_case_images(folder, stem, c.image);
            if (i % 2 == 1 && c.reference) write_difference_heatmap(folder, stem, "reference", c.image, to_image(*c.reference));
        });
    });
}

void SweepRunner::wait_for_images() {
    if (!images_in_flight_.valid()) return;
    const auto start = steady::now();
    images_in_flight_.get();  // a failed write throws here
    accounting_.images_s += seconds_since(start);
}

void SweepRunner::add_cpu_clock(const Group& group, CaseResult& r, const CaseRenderer& renderer) {
    const CpuTiming cpu = cpu_clock_->measure(r.id, renderer);
    accounting_.measured_s += cpu.elapsed_s;
    r.cpu_wall_ns = cpu.wall_ns_per_frame, r.cpu_time_ns = cpu.cpu_ns_per_frame, r.submit_ns = cpu.submit_ns_per_frame;
    r.cpu_iterations = cpu.iterations;
    // Submission is per frame; the median is per scene draw.
    r.cpu_bound = group.plan.submission_bound || is_cpu_bound(group.plan.clock.mode, r.submit_ns, r.median_ns * group.plan.draws_per_frame);
}

// Each member's counting frame, outside the measured batches, is also the
// frame its image is read from: the members share one target, RGBA32F
// whatever the measured frames drew into.
void SweepRunner::count_and_score(Group& group, std::vector<CaseResult>& out) {
    if (facts_.timing_target != ColourFormat::rgba32f) draw_into_float(group.members);
    const bool scored = settings_.reference || !settings_.images.empty();
    std::vector<Image> frames;
    for (std::size_t i = 0; i < out.size(); ++i) {
        CaseRenderer& renderer = *group.members[i].renderer;
        counters_->count(renderer, references_->gbuffer(*group.members[i].prepared), out[i], accounting_.counting);
        if (!scored) continue;
        const auto read_start = steady::now();
        frames.push_back(renderer.read());
        accounting_.reference_s += seconds_since(read_start);
    }
    std::vector<CaseImages> images;
    if (scored) images = score_images(group, out, std::move(frames));
    start_writing(std::move(images));
}

// A group after its last visit: its numbers (case_result_of), the CPU clock,
// the counts and scores, the Pareto front, and the cache.
std::vector<CaseResult> SweepRunner::finish(Group& group) {
    const GroupSamples& samples = group.sampler->samples();
    for (const MemberSamples& s : samples.members) accounting_.warmup_s += s.warmup_s, accounting_.measured_s += s.measuring_s;
    const GroupMeasurement measured{.samples = &samples, .baseline = group.baseline, .draws_per_frame = group.plan.draws_per_frame,
                                    .anchor_draws_per_frame = facts_.anchor.draws_per_frame,
                                    .max_noise = settings_.sampling.stopping.max_noise};
    const std::string& baseline = group.members[group.baseline].sweep_case.id;
    std::vector<CaseResult> out;
    for (std::size_t i = 0; i < group.members.size(); ++i) {
        const GroupMember& m = group.members[i];
        out.push_back(case_result_of(described(m, group.id, baseline, group.plan, group.sampler->visits_done()), measured, i));
        add_cpu_clock(group, out.back(), *m.renderer);
    }
    count_and_score(group, out);
    mark_pareto_front(out);
    if (cache_)
        for (std::size_t i = 0; i < out.size(); ++i) cache_->store(group.members[i].key, out[i]);
    return out;
}

namespace {

// Unscored cases compare on time alone.
double max_error(const CaseResult& c) { return c.reference ? c.reference->max_abs : 0; }

}  // namespace

void mark_pareto_front(std::vector<CaseResult>& cases) {
    for (CaseResult& a : cases) {
        a.pareto = true;
        for (const CaseResult& b : cases) {
            const bool no_worse = b.median_ns <= a.median_ns && max_error(b) <= max_error(a);
            const bool better = b.median_ns < a.median_ns || max_error(b) < max_error(a);
            if (&a != &b && no_worse && better) a.pareto = false;
        }
    }
}

}  // namespace litbench
