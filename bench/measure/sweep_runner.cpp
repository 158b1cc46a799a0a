#include "measure/sweep_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <map>
#include <fstream>
#include <memory>

#include <fmt/chrono.h>
#include <fmt/core.h>

#include "compare/heatmap.hpp"
#include "core/file_stem.hpp"
#include "draw/render_case.hpp"
#include "measure/cpu_clock.hpp"
#include "measure/statistics.hpp"
#include "reference/reference_cache.hpp"

namespace litbench {
namespace {

using steady = std::chrono::steady_clock;

double seconds_since(steady::time_point start) { return std::chrono::duration<double>(steady::now() - start).count(); }

const char* to_string(StopReason reason) {
    switch (reason) {
        case StopReason::converged: return "converged";
        case StopReason::timed_out: return "timed out";
        case StopReason::settled: return "settled";
        case StopReason::none: break;
    }
    return "running";
}

std::string now_iso8601() {
    const std::time_t t = std::time(nullptr);
    return fmt::format("{:%Y-%m-%dT%H:%M:%SZ}", fmt::gmtime(t));
}

struct GroupMember {
    const SweepCase* sweep_case;
    std::unique_ptr<PreparedCase> prepared;
    std::unique_ptr<CaseRenderer> renderer;
    double compile_s = 0;
};

void fill_statistics(CaseResult& r, const MemberSamples& m, const StoppingSettings& stopping) {
    const Summary s = summarize(m.ns_per_frame);
    const Interval ci = median_confidence_interval(m.ns_per_frame);
    r.samples_ns = m.ns_per_frame;
    r.noise_history = m.noise_history;
    r.median_ns = s.median, r.mean_ns = s.mean, r.min_ns = s.min, r.ci_low_ns = ci.low, r.ci_high_ns = ci.high;
    r.noise = m.decision.noise;
    r.stop_reason = to_string(m.decision.reason);
    r.noisy = r.noise > stopping.max_noise;
    r.outliers = mad_outliers(m.ns_per_frame).size();
    r.drift = m.ns_per_frame.size() >= 2 ? drift(m.ns_per_frame) : 0;
    r.frames_per_sample = m.frames_per_sample;
    r.warmup_batches = m.warmup_batches;
    r.measuring_s = m.measuring_s;
    r.warmup_s = m.warmup_s;
}

CaseResult describe(const GroupMember& m, const std::string& group, const std::string& baseline, TimerMode mode) {
    CaseResult r;
    r.id = m.sweep_case->id;
    r.variant = m.sweep_case->variant->id;
    r.family = m.sweep_case->variant->family;
    r.scene = m.prepared->request.scene;
    r.group = group;
    r.baseline = baseline;
    r.axes = m.sweep_case->axes;
    r.width = m.prepared->request.width;
    r.height = m.prepared->request.height;
    r.clock = to_string(mode);
    r.compile_s = m.compile_s;
    r.measured_at = now_iso8601();
    return r;
}

// The reference is double; the heatmap compares in float, which is far finer
// than the 8-bit colour map can show.
void write_reference_heatmap(const std::filesystem::path& folder, const std::string& id, const Image& image,
                             const ReferenceImage& reference, double max_abs) {
    Image as_float = image;
    for (std::size_t p = 0; p < reference.rgb.size() / 3; ++p)
        for (std::size_t c = 0; c < 3; ++c) as_float.pixels[p * 4 + c] = static_cast<float>(reference.rgb[p * 3 + c]);
    const double scale = std::isfinite(max_abs) && max_abs > 0 ? max_abs : 1.0;
    write_heatmap(folder / fmt::format("{}.heat-{:.1e}.png", case_file_stem(id), scale), image, as_float, scale);
}

}  // namespace

SweepRunner::SweepRunner(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, RunSettings settings)
    : context_(&context), catalogue_(&catalogue), paths_(&paths), settings_(settings) {
    if (!settings_.cache.empty()) cache_.emplace(settings_.cache);
}

std::string SweepRunner::cache_key_of(const PreparedCase& p, const std::string& id) const {
    std::ifstream scene(p.scene.spec.file, std::ios::binary);
    const StoppingSettings& s = settings_.sampling.stopping;
    return cache_key({.vertex_source = p.sources.vertex.text,
                      .fragment_source = p.sources.fragment.text,
                      .scene_text = std::string(std::istreambuf_iterator<char>(scene), {}),
                      .axes = id,
                      .width = p.request.width,
                      .height = p.request.height,
                      .device = context_->info().renderer + "|" + context_->info().version,
                      .settings = fmt::format("{}|{}|{}|{}|{}|{}|{}", s.max_noise, s.min_samples, s.timeout_s,
                                              settings_.sampling.sample_target_s, settings_.sampling.seed,
                                              settings_.cpu_min_time_s, settings_.reference)});
}

std::optional<std::vector<CaseResult>> SweepRunner::cached_group(const std::vector<std::string>& keys) const {
    if (!cache_ || settings_.force) return std::nullopt;
    std::vector<CaseResult> found;
    for (const auto& key : keys) {
        auto hit = cache_->find(key);
        if (!hit) return std::nullopt;
        found.push_back(std::move(*hit));
    }
    return found;
}

void SweepRunner::run(const Sweep& sweep, RunResults& results, const RunEvents& events) {
    const auto start = steady::now();
    std::set<std::string> done;
    for (const auto& c : results.cases) done.insert(c.id);
    std::map<std::string, std::vector<const SweepCase*>> groups;
    for (const SweepCase& c : sweep.cases)
        if (!done.contains(c.id)) groups[c.group].push_back(&c);
    const CpuClock cpu_clock(settings_.cpu_min_time_s);
    ReferenceCache references(*context_, *paths_);
    ProgramCache programs = settings_.cache.empty()
                                ? ProgramCache()
                                : ProgramCache(settings_.cache / "programs", context_->info().renderer + "|" + context_->info().version);
    std::size_t finished = done.size();
    const std::size_t total = done.size() + [&] { std::size_t n = 0; for (auto& [g, m] : groups) n += m.size(); return n; }();

    for (const auto& [group_id, cases] : groups) {
        if (events.progress) events.progress(finished, total, group_id);
        std::vector<GroupMember> members;
        std::vector<std::string> keys;
        for (const SweepCase* c : cases) {
            members.push_back({c, std::make_unique<PreparedCase>(prepare_case(*catalogue_, *paths_, context_->info().limits, c->request)), nullptr});
            keys.push_back(cache_key_of(*members.back().prepared, c->id));
        }
        // A group is reused whole or measured whole: its ratios come from one interleaved sampling.
        if (auto cached = cached_group(keys)) {
            for (CaseResult& r : *cached) r.reused = true;
            results.cases.insert(results.cases.end(), cached->begin(), cached->end());
            finished += cached->size();
            if (events.group_finished) events.group_finished(results);
            continue;
        }
        for (GroupMember& m : members) {
            const auto compile_start = steady::now();
            m.renderer = std::make_unique<CaseRenderer>(*context_, *m.prepared, &programs);
            m.renderer->draw_batch(1);
            glFinish();  // drivers compile lazily, on the first draw
            m.compile_s = seconds_since(compile_start);
            accounting_.compile_s += m.compile_s;
        }
        if (!timer_decided_) {
            const auto check_start = steady::now();
            const std::vector<double> warm = warm_up(*members.front().renderer, settings_.sampling);
            const double frame_ns = *std::ranges::min_element(warm);
            const int frames = std::max(1, static_cast<int>(std::ceil(settings_.sampling.sample_target_s * 1e9 / frame_ns)));
            // Three trials per mode, one when a frame is slow enough that three would dominate the run.
            const CaseRenderer& first = *members.front().renderer;
            timer_ = decide_timer_mode(run_timer_trials([&](int n) { first.draw_batch(n); }, frames, frame_ns < 50e6 ? 3 : 1));
            timer_decided_ = true;
            accounting_.timer_check_s += seconds_since(check_start);
        }
        std::vector<const CaseRenderer*> renderers;
        for (const auto& m : members) renderers.push_back(m.renderer.get());
        const GroupSamples samples = sample_group(renderers, timer_.mode, settings_.sampling);
        for (const auto& s : samples.members) {
            accounting_.warmup_s += s.warmup_s;
            accounting_.measured_s += s.measuring_s;
        }

        const std::string baseline = baseline_of(cases);
        std::size_t baseline_index = 0;
        for (std::size_t i = 0; i < cases.size(); ++i)
            if (cases[i]->id == baseline) baseline_index = i;
        std::vector<CaseResult> group_results;
        for (std::size_t i = 0; i < members.size(); ++i) {
            CaseResult r = describe(members[i], group_id, baseline, timer_.mode);
            fill_statistics(r, samples.members[i], settings_.sampling.stopping);
            const Ratio ratio = median_ratio(samples.members[i].ns_per_frame, samples.members[baseline_index].ns_per_frame);
            r.ratio = ratio.value, r.ratio_low = ratio.ci.low, r.ratio_high = ratio.ci.high;

            const CpuTiming cpu = cpu_clock.measure(r.id, *members[i].renderer);
            accounting_.measured_s += cpu.elapsed_s;
            r.cpu_wall_ns = cpu.wall_ns_per_frame, r.cpu_time_ns = cpu.cpu_ns_per_frame, r.submit_ns = cpu.submit_ns_per_frame;
            r.cpu_iterations = cpu.iterations;

            if (settings_.reference || !settings_.images.empty()) {
                const auto reference_start = steady::now();
                members[i].renderer->draw_batch(1);
                const Image image = members[i].renderer->read();
                if (settings_.reference) {
                    const ReferenceImage& reference = references.reference(*members[i].prepared);
                    const ReferenceError e = reference_error(image, reference);
                    r.ref_max_abs = e.max_abs, r.ref_p99_abs = e.p99_abs, r.ref_mean_abs = e.mean_abs, r.ref_psnr_db = e.psnr_db;
                    if (!settings_.images.empty()) write_reference_heatmap(settings_.images, r.id, image, reference, e.max_abs);
                }
                if (!settings_.images.empty()) {
                    write_image(settings_.images / (case_file_stem(r.id) + ".png"), image);
                    write_image(settings_.images / (case_file_stem(r.id) + ".exr"), image);
                }
                accounting_.reference_s += seconds_since(reference_start);
            }
            group_results.push_back(std::move(r));
        }
        mark_pareto_front(group_results);
        if (cache_)
            for (std::size_t i = 0; i < group_results.size(); ++i) cache_->store(keys[i], group_results[i]);
        results.cases.insert(results.cases.end(), group_results.begin(), group_results.end());
        finished += members.size();
        accounting_.total_s = seconds_since(start);
        if (events.group_finished) events.group_finished(results);
    }
    accounting_.total_s = seconds_since(start);
    if (events.progress) events.progress(finished, total, "");
}

void mark_pareto_front(std::vector<CaseResult>& cases) {
    for (CaseResult& a : cases) {
        a.pareto = true;
        for (const CaseResult& b : cases) {
            const bool no_worse = b.median_ns <= a.median_ns && b.ref_max_abs <= a.ref_max_abs;
            const bool better = b.median_ns < a.median_ns || b.ref_max_abs < a.ref_max_abs;
            if (&a != &b && no_worse && better) a.pareto = false;
        }
    }
}

}  // namespace litbench
