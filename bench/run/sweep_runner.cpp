#include "run/sweep_runner.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <fstream>
#include <map>
#include <memory>
#include <numeric>
#include <random>

#include <fmt/core.h>

#include "core/build_info.hpp"
#include "core/hash.hpp"
#include "draw/render_case.hpp"
#include "measure/cpu_clock.hpp"
#include "measure/gl_case_probe.hpp"
#include "measure/statistics.hpp"
#include "measure/timer_calibration.hpp"
#include "reference/reference_cache.hpp"
#include "run/sweep_group.hpp"

namespace litbench {
namespace {

using steady = std::chrono::steady_clock;

double seconds_since(steady::time_point start) { return std::chrono::duration<double>(steady::now() - start).count(); }

constexpr std::uint32_t max_padding_bytes = 1 << 20;
const std::string anchor_case_id = "the anchor workload";  // what a message about its timings calls it

// "family/v@scene/axes" -> "family/v~aa@scene/axes": the copy is a case of its own.
std::string copy_id(const std::string& id) {
    const auto at = id.find('@');
    return id.substr(0, at) + "~aa" + (at == std::string::npos ? "" : id.substr(at));
}

}  // namespace

std::string source_hash(const ProgramSources& sources) {
    return fmt::format("{:016x}", fnv1a_64(sources.vertex.text + '\x1f' + sources.fragment.text));
}

SweepRunner::SweepRunner(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, RunSettings settings)
    : context_(&context),
      catalogue_(&catalogue),
      paths_(&paths),
      settings_(std::move(settings)),
      anchor_spec_(load_anchor(paths)),
      layout_random_(settings_.sampling.seed) {
    if (!settings_.cache.empty()) cache_.emplace(settings_.cache);
    references_ = std::make_unique<ReferenceCache>(*context_, *paths_);
    cpu_clock_ = std::make_unique<CpuClock>(settings_.cpu_min_time_s);
    counters_ = std::make_unique<CostCounters>(*context_, *catalogue_, *paths_, settings_.shader_clock);
}

SweepRunner::~SweepRunner() {
    if (images_in_flight_.valid()) images_in_flight_.wait();  // its failure, if any, was not asked for
}

std::unique_ptr<ProgramCache> SweepRunner::program_cache() const {
    if (settings_.cache.empty()) return std::make_unique<ProgramCache>();
    return std::make_unique<ProgramCache>(settings_.cache / "programs", context_->info().renderer + "|" + context_->info().version);
}

std::string SweepRunner::cache_key_of(const PreparedCase& p, const std::string& id) const {
    std::ifstream scene(p.scene.spec.file, std::ios::binary);
    const SamplingSettings& sampling = settings_.sampling;
    const StoppingSettings& s = sampling.stopping;
    return cache_key({.vertex_source = p.sources.vertex.text,
                      .fragment_source = p.sources.fragment.text,
                      .scene_text = std::string(std::istreambuf_iterator<char>(scene), {}),
                      .axes = id,
                      .width = p.request.width,
                      .height = p.request.height,
                      .device = context_->info().renderer + "|" + context_->info().version,
                      .settings = fmt::format("{}|{}|{}|{}|{}|{}|{}|visits {}|{}|anchor {}", s.max_noise, s.min_samples, s.timeout_s,
                                              sampling.sample_target_s, sampling.seed, settings_.cpu_min_time_s,
                                              settings_.reference, sampling.visits, to_string(timer_.mode), anchor_hash_),
                      .litbench = build_info().version + "|" + build_info().git_commit});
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

// The anchor workload at the sweep's first size, and its hash: runs'
// anchors compare only where their GLSL, scene file and size are the same.
void SweepRunner::prepare_anchor(int width, int height) {
    anchor_ = std::make_unique<PreparedCase>(prepare_case(anchor_spec_.variant, anchor_spec_.scene, *paths_, context_->info().limits,
                                                          {.scene = "anchor", .width = width, .height = height}));
    std::ifstream scene(anchor_spec_.scene.file, std::ios::binary);
    anchor_hash_ = fmt::format("{:016x}", fnv1a_64(fmt::format("{}\x1f{}x{}\x1f{}", source_hash(anchor_->sources), width, height,
                                                               std::string(std::istreambuf_iterator<char>(scene), {}))));
}

// The clock every group measures with, and on a hardware GPU the anchor's work raised until it scales.
void SweepRunner::decide_timer(int width, int height) {
    const auto check_start = steady::now();
    // A software renderer's "GPU" is this machine's CPU, which the wall clock
    // measures; its timer queries do not bracket the frame (gpu/wall 0.006 to
    // 0.03 on llvmpipe), and under heavy load a calibration could still pass
    // one, changing the clock, and with it the cache key, from run to run.
    const GlInfo& info = context_->info();
    if (is_software_renderer(info.device_extensions, info.renderer)) {
        timer_ = {.mode = TimerMode::wall, .agreement = 1,
                  .reason = fmt::format("a software renderer ({}): its GPU is this CPU, which the wall clock measures", info.renderer)};
        work_.warmup_s = 0;
    } else {
        facts_.device = calibrate_timer(*paths_, width, height, settings_.sampling.sample_target_s);
        timer_ = facts_.device->decision;
        // The anchor is a case like any: its work raised once for the run, so
        // that every group's ratios to it share one anchor frame.
        std::unique_ptr<CaseRenderer> anchor;
        allocate(anchor, *anchor_, program_cache().get());
        GlCaseProbe probe(*anchor, anchor_case_id);
        facts_.anchor = raise_work_until_it_scales(probe, timer_.mode, work_);
        facts_.timing_target = ColourFormat::rgba8;
        sensor_ = open_gpu_sensor(info.vendor, info.renderer);
        if (sensor_) facts_.sensor = sensor_->source();
    }
    timer_decided_ = true;
    accounting_.timer_check_s += seconds_since(check_start);
}

namespace {

// Probes of a group's members, then of the pass's anchor: one allocation, so the pointers stay.
std::vector<GlCaseProbe> probes_of(std::vector<GroupMember>& members, CaseRenderer& anchor) {
    std::vector<GlCaseProbe> probes;
    probes.reserve(members.size() + 1);
    for (GroupMember& m : members) probes.emplace_back(*m.renderer, m.sweep_case.id);
    probes.emplace_back(anchor, anchor_case_id);
    return probes;
}

std::vector<CaseProbe*> pointers(std::vector<GlCaseProbe>& probes) {
    std::vector<CaseProbe*> out;
    for (GlCaseProbe& p : probes) out.push_back(&p);
    return out;
}

}  // namespace

// On a group's first visit on a hardware device: every member's own frame,
// and the anchor's, must agree with the device's timer, and members whose
// time does not scale with their work get more of it (the same for all, so
// the ratios stay comparable). A software renderer's group stays on the wall
// clock, as the device does, without checks.
void SweepRunner::plan_group_measurement(Group& group) {
    group.plan = {.clock = timer_};
    if (!facts_.device) return;
    std::vector<GlCaseProbe> probes = probes_of(group.members, *pass_anchor_);
    std::vector<CaseProbe*> all = pointers(probes);
    CaseProbe* anchor = all.back();
    all.pop_back();
    group.plan = plan_group(timer_, all, *anchor, work_);
    facts_.groups[group.id] = group.plan;
}

// Later visits: the GPU kept busy first, so that it samples at the clocks
// the group was checked at (scoring and compiling let it idle between groups).
void SweepRunner::keep_group_busy(Group& group) {
    if (!facts_.device || !(work_.warmup_s > 0)) return;
    std::vector<GlCaseProbe> probes = probes_of(group.members, *pass_anchor_);
    accounting_.warmup_s += keep_busy(pointers(probes), work_.warmup_s);
}

// The GPU's readings around the visit just sampled, with the frames it drew.
void SweepRunner::record_visit_clocks(const Group& group, const GpuReading& before) {
    const int visit = group.sampler->visits_done() - 1;
    double frames = 0;
    for (const MemberSamples& m : group.sampler->samples().members)
        frames += static_cast<double>(std::ranges::count(m.visit_of, visit)) * m.frames_per_sample;
    facts_.visits.push_back(visit_clocks(group.id, visit, before, sensor_->read(), frames));
}

// A renderer made, with its first-use costs paid. Returns its seconds. (On
// llvmpipe, the first full frame after draw_first is no slower than the
// next, as after a full first frame: over 108 cases, first/second frame
// median 0.98 against 1.01, 90th percentile 1.24 against 1.41.)
double SweepRunner::allocate(std::unique_ptr<CaseRenderer>& renderer, const PreparedCase& prepared, ProgramCache* programs,
                             CaseBuffers buffers) {
    const auto start = steady::now();
    renderer = std::make_unique<CaseRenderer>(*context_, prepared, programs, std::move(buffers));
    renderer->draw_first();
    glFinish();
    const double seconds = seconds_since(start);
    accounting_.compile_s += seconds;
    return seconds;
}

void SweepRunner::visit(Group& group) {
    const bool first = group.sampler->visits_done() == 0;
    // Programs are made afresh per visit too (from the binaries on disk when
    // there is a cache), so each visit runs newly JIT-compiled code: where a
    // driver puts a shader's machine code moves its speed by several per cent.
    const std::unique_ptr<ProgramCache> programs = program_cache(), copies = program_cache();
    // One render target and one set of meshes for the whole group, so that
    // where they lie in memory is common to every member and cancels in the
    // ratios. What is left to each member (program, lights) is allocated in a
    // shuffled order with random padding between, so that no member lands at
    // the same place relative to the others in every visit (the same sequence
    // of allocations would give the same layout each time).
    group.padding.assign(1, std::string(layout_random_() % max_padding_bytes, '\1'));
    group.buffers = allocate_buffers(*group.members[group.baseline].prepared, facts_.timing_target);
    std::vector<std::size_t> order(group.members.size());
    std::iota(order.begin(), order.end(), 0);
    std::shuffle(order.begin(), order.end(), layout_random_);
    for (const std::size_t i : order) {
        group.padding.emplace_back(layout_random_() % max_padding_bytes, '\1');
        GroupMember& m = group.members[i];
        const double compile_s = allocate(m.renderer, *m.prepared, m.aa_copy ? copies.get() : programs.get(), group.buffers);
        if (first) m.compile_s = compile_s;
    }
    wait_for_images();
    if (first) {
        const auto check_start = steady::now();
        plan_group_measurement(group);
        accounting_.timer_check_s += seconds_since(check_start);
    } else {
        keep_group_busy(group);
    }
    for (GroupMember& m : group.members) m.renderer->set_draws_per_frame(group.plan.draws_per_frame);
    std::vector<const CaseRenderer*> renderers;
    for (const GroupMember& m : group.members) renderers.push_back(m.renderer.get());
    renderers.push_back(pass_anchor_.get());
    const GpuReading before = sensor_ ? sensor_->read() : GpuReading{};
    group.sampler->visit(renderers, group.plan.clock.mode);
    if (sensor_) record_visit_clocks(group, before);
    const MemberSamples& anchor = group.sampler->samples().anchor();
    std::vector<double> visit_samples;
    for (std::size_t i = 0; i < anchor.ns_per_frame.size(); ++i)
        if (anchor.visit_of[i] == group.sampler->visits_done() - 1)
            visit_samples.push_back(anchor.ns_per_frame[i] / facts_.anchor.draws_per_frame);
    if (!visit_samples.empty()) anchor_samples_.push_back(std::move(visit_samples));
}

// Phase 1: a group's members prepared (GLSL assembled, scene built), keyed
// for the cache, with the A/A copy where asked.
SweepRunner::Group SweepRunner::prepare_group(const std::string& group_id, const std::vector<const SweepCase*>& cases) const {
    Group g{.id = group_id};
    const std::string baseline = baseline_of(cases);
    for (const SweepCase* c : cases) {
        auto prepared = std::make_unique<PreparedCase>(prepare_case(*catalogue_, *paths_, context_->info().limits, c->request));
        const std::string key = cache_key_of(*prepared, c->id);
        if (c->id == baseline) g.baseline = g.members.size();
        g.members.push_back({*c, std::move(prepared), nullptr, key});
    }
    if (settings_.aa_groups && std::regex_search(baseline, *settings_.aa_groups)) {
        SweepCase copy = g.members[g.baseline].sweep_case;
        copy.id = copy_id(copy.id);
        auto prepared = std::make_unique<PreparedCase>(*g.members[g.baseline].prepared);
        const std::string key = cache_key_of(*prepared, copy.id);
        g.members.push_back({std::move(copy), std::move(prepared), nullptr, key, 0, true});
    }
    return g;
}

// Phase 2: a group is reused whole or measured whole, since its ratios come
// from one paired sampling. True when it was reused.
bool SweepRunner::reuse_cached(const Group& group, RunResults& results) const {
    std::vector<std::string> keys;
    for (const GroupMember& m : group.members) keys.push_back(m.key);
    std::optional<std::vector<CaseResult>> cached = cached_group(keys);
    if (!cached) return false;
    for (CaseResult& r : *cached) r.reused = true;
    results.cases.insert(results.cases.end(), cached->begin(), cached->end());
    return true;
}

// Phase 3: the static instruction mixes of every variant to be measured,
// before anything is timed.
void SweepRunner::count_static_mixes(const std::vector<Group>& groups) {
    std::vector<const VariantSpec*> variants;
    for (const Group& g : groups)
        for (const GroupMember& m : g.members) variants.push_back(m.prepared->variant);
    counters_->count_mixes(variants, accounting_.counting);
}

// Phase 4: every group visited once per pass, the passes in fresh shuffles;
// after a group's last visit it is finished and handed to the caller.
void SweepRunner::measure_in_passes(std::vector<Group>& groups, RunResults& results, const RunEvents& events, Progress progress,
                                    steady::time_point start) {
    const auto visits = static_cast<std::size_t>(std::max(1, settings_.sampling.visits));
    std::mt19937 shuffle(settings_.sampling.seed);
    std::vector<std::size_t> order(groups.size());
    std::iota(order.begin(), order.end(), 0);
    for (std::size_t v = 0; v < visits; ++v) {
        std::shuffle(order.begin(), order.end(), shuffle);
        // One anchor per pass over the groups, made afresh like the members:
        // visits are passes, so its layout and code placement still vary
        // from visit to visit, as the clustered intervals assume.
        if (!groups.empty()) {
            allocate(pass_anchor_, *anchor_, program_cache().get());
            pass_anchor_->set_draws_per_frame(facts_.anchor.draws_per_frame);
        }
        for (const std::size_t gi : order) {
            Group& g = groups[gi];
            if (events.progress)
                events.progress(progress.steps, progress.total_steps, visits > 1 ? fmt::format("{} (visit {}/{})", g.id, v + 1, visits) : g.id);
            visit(g);
            progress.steps += g.members.size();
            if (v + 1 < visits) {
                for (GroupMember& m : g.members) m.renderer.reset();  // the next visit allocates afresh
                g.buffers = {};
                g.padding.clear();
                continue;
            }
            std::vector<CaseResult> measured = finish(g);
            results.cases.insert(results.cases.end(), measured.begin(), measured.end());
            g = Group{};  // its GL objects and prepared data are no longer needed
            accounting_.total_s = seconds_since(start);
            if (events.group_finished) events.group_finished(results);
        }
    }
    pass_anchor_.reset();
    if (events.progress) events.progress(progress.total_steps, progress.total_steps, "");
}

void SweepRunner::run(const Sweep& sweep, RunResults& results, const RunEvents& events) {
    const auto start = steady::now();
    std::set<std::string> done;
    for (const auto& c : results.cases) done.insert(c.id);
    std::map<std::string, std::vector<const SweepCase*>> by_group;
    for (const SweepCase& c : sweep.cases)
        if (!done.contains(c.id)) by_group[c.group].push_back(&c);
    if (by_group.empty()) return;
    if (!timer_decided_) {
        prepare_anchor(sweep.cases.front().request.width, sweep.cases.front().request.height);
        decide_timer(sweep.cases.front().request.width, sweep.cases.front().request.height);
    }

    std::vector<Group> groups;
    std::size_t reused = done.size(), total = done.size();
    for (const auto& [group_id, cases] : by_group) {
        Group g = prepare_group(group_id, cases);
        total += g.members.size();
        if (reuse_cached(g, results)) {
            reused += g.members.size();
            if (events.group_finished) events.group_finished(results);
            continue;
        }
        SamplingSettings sampling = settings_.sampling;
        sampling.seed ^= static_cast<std::uint32_t>(fnv1a_64(group_id));  // each group its own orders
        GroupSampler::Layout layout{.baseline = g.baseline, .anchor_id = anchor_case_id};
        for (const GroupMember& m : g.members) layout.member_ids.push_back(m.sweep_case.id);
        g.sampler = std::make_unique<GroupSampler>(std::move(layout), sampling);
        groups.push_back(std::move(g));
    }
    count_static_mixes(groups);
    // Progress counts member visits: every visit of every member is one step.
    const auto visits = static_cast<std::size_t>(std::max(1, settings_.sampling.visits));
    measure_in_passes(groups, results, events, {.steps = reused * visits, .total_steps = total * visits}, start);
    wait_for_images();
    accounting_.total_s = seconds_since(start);
}

AnchorSummary SweepRunner::anchor() const {
    AnchorSummary a{.hash = anchor_hash_};
    if (anchor_samples_.empty()) return a;
    const Estimate e = clustered_median(anchor_samples_);
    a.median_ns = e.value, a.ci = e.ci;
    return a;
}

}  // namespace litbench
