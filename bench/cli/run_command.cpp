#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <optional>
#include <set>

#include <fmt/chrono.h>
#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/progress_line.hpp"
#include "cli/run_end.hpp"
#include "core/error.hpp"
#include "core/filter_pattern.hpp"
#include "core/folder_lock.hpp"
#include "core/hash.hpp"
#include "core/machine_load.hpp"
#include "core/parse.hpp"
#include "gl/driver_threads.hpp"
#include "report/python_script.hpp"
#include "run/sweep_runner.hpp"
#include "sweep/shard.hpp"

namespace litbench::cli {
namespace {

struct RunOptions {
    std::string filter, family, size = "800x600", out, shard = "1/1", max_noise_text = "0.01";
    std::vector<std::string> axes, sets, baselines;
    double max_noise = 0.01, timeout_s = 5, cpu_min_time_s = 0.05, sample_ms = 1;
    std::size_t min_samples = 10;
    int visits = 1;
    std::string aa;  // regex on baseline ids: their groups measure an A/A copy
    std::uint32_t seed = 1;
    ImagesOption images;
    bool resume = false, no_reference = false, no_chart = false, force = false, list = false, wait = false;
    bool verbose = false, quiet = false, shader_clock = false, require_hardware = false;
    std::string cache = "results/.cache";
    std::string history = default_history_file;
};

std::string slug(std::string text) {
    for (char& c : text)
        if (!std::isalnum(static_cast<unsigned char>(c))) c = '-';
    return text.substr(0, 32);
}

std::filesystem::path default_out(const GlInfo& info) {
    const std::time_t t = std::time(nullptr);
    return std::filesystem::path("results") / fmt::format("{:%Y%m%d-%H%M%S}-{}", fmt::localtime(t), slug(info.renderer.substr(0, info.renderer.find(' '))));
}

SweepOptions sweep_options(const RunOptions& o, const Shard& shard) {
    SweepOptions s{.filter = o.filter, .family = o.family};
    std::tie(s.width, s.height) = size_argument(o.size);
    for (const auto& a : o.axes) add_axis_argument(a, s.axes);
    for (const auto& set : o.sets) s.sets.insert(assignment_argument(set));
    s.shard = shard;
    return s;
}

std::optional<std::string> environment_variable(const std::string& name) {
    const char* value = std::getenv(name.c_str());
    return value ? std::optional<std::string>(value) : std::nullopt;
}

// What a sweep (or one shard of it) would measure, one id a line on stdout; no GL context.
int list_cases(const Catalogue& catalogue, const SweepOptions& sweep_opts, const ScheduledShard& shard) {
    const Sweep sweep = expand_sweep(catalogue, unbounded_limits, sweep_opts);
    std::set<std::string> groups;
    for (const auto& c : sweep.cases) {
        fmt::print("{}\n", c.id);
        groups.insert(c.group);
    }
    fmt::print(stderr, "{} cases in {} groups, shard {} ({}); a case over a device's light capacity is skipped when it runs\n",
               sweep.cases.size(), groups.size(), to_string(shard.shard), shard.source);
    return 0;
}

std::vector<std::string> absolute_paths(const std::vector<std::string>& folders) {
    std::vector<std::string> out;
    for (const std::string& f : folders) out.push_back(absolute_folder(f).string());
    return out;
}

RunContext run_context(const GlInfo& info, const RunOptions& o, const ScheduledShard& shard, const CommonOptions& common) {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    RunContext c = device_context(info);
    c.host_name = host;
    c.num_cpus = static_cast<int>(::sysconf(_SC_NPROCESSORS_ONLN));
    c.cpu_model = cpu_model();
    c.size = o.size;
    c.settings = RunSettingsRecord{.max_noise = o.max_noise, .timeout_s = o.timeout_s, .sample_ms = o.sample_ms,
                                   .cpu_min_time_s = o.cpu_min_time_s, .min_samples = o.min_samples, .seed = o.seed,
                                   .visits = o.visits, .filter = o.filter, .family = o.family, .aa = o.aa,
                                   .shard = to_string(shard.shard), .axes = o.axes, .sets = o.sets, .reference = !o.no_reference,
                                   .data = data_option(data_paths(common.data_root)),
                                   .variant_folders = absolute_paths(common.variant_dirs), .device = common.device};
    c.shard_source = shard.source;
    c.machine.start = load_record(machine_load());
    return c;
}

// Per scene the sweep draws, a hash of its file: compare refuses runs whose scenes differ.
std::map<std::string, std::string> scene_file_hashes(const Catalogue& catalogue, const Sweep& sweep) {
    std::map<std::string, std::string> hashes;
    for (const SweepCase& c : sweep.cases) {
        const SceneSpec scene = catalogue.scene(c.request.scene);
        std::ifstream in(scene.file, std::ios::binary);
        hashes[scene.name] = fmt::format("{:016x}", fnv1a_64(std::string(std::istreambuf_iterator<char>(in), {})));
    }
    return hashes;
}

// How the context measured: without the debug bit, with the drivers' threads off.
nlohmann::json measuring_json(const GlInfo& info, const std::vector<DriverSetting>& driver_threads) {
    nlohmann::json threads = nlohmann::json::object();
    for (const DriverSetting& d : driver_threads) threads[d.name] = {{"value", d.value}, {"before", d.before}};
    return {{"debug_context", info.debug_context}, {"driver_threads", threads}};
}

TimerRecord timer_record(const TimerDecision& timer) { return {.mode = timer.mode, .agreement = timer.agreement, .reason = timer.reason}; }

AnchorRecord anchor_record(const AnchorSummary& a) {
    return {.hash = a.hash, .median_ns = a.median_ns, .ci_low_ns = a.ci.low, .ci_high_ns = a.ci.high};
}

nlohmann::json accounting_json(const RunAccounting& a) {
    return {{"total_s", a.total_s},           {"measured_s", a.measured_s},         {"warmup_s", a.warmup_s},
            {"compile_s", a.compile_s},       {"reference_s", a.reference_s},       {"images_s", a.images_s},
            {"timer_check_s", a.timer_check_s}, {"counting_s", a.counting.pipeline_s}, {"static_mix_s", a.counting.static_mix_s},
            {"shader_clock_s", a.counting.clock_s}};
}

// What the runner knows only once it has run: its clock, its anchor, its calibration and where the time went.
void record_runner(RunContext& c, const SweepRunner& runner) {
    c.timer = timer_record(runner.timer());
    c.anchor = anchor_record(runner.anchor());
    c.calibration = to_json(runner.calibration());
    c.accounting = accounting_json(runner.accounting());
}

// For --resume after a crash. Each costs more as the results grow (0.4 s
// at the end of the main job's run), so the next waits 100 times as long as
// this one took (and at least 5 s): snapshots stay under 1% of the run.
class Snapshots {
public:
    Snapshots(const std::filesystem::path& out, const SweepRunner& runner) : out_(out), runner_(runner) {}
    void operator()(const RunResults& so_far) {
        using steady = std::chrono::steady_clock;
        const auto start = steady::now();
        if (next_ && start < *next_) return;
        RunResults snapshot = so_far;
        snapshot.context.timer = timer_record(runner_.timer());
        snapshot.context.anchor = anchor_record(runner_.anchor());
        write_results_json(out_, snapshot);
        next_ = steady::now() + std::max<steady::duration>(std::chrono::seconds(5), 100 * (steady::now() - start));
    }

private:
    std::filesystem::path out_;
    const SweepRunner& runner_;
    std::optional<std::chrono::steady_clock::time_point> next_;
};

int draw_report(const DataPaths& paths, const std::filesystem::path& out, const RunOptions& o) {
    std::vector<std::string> chart_arguments = {out.string()};
    if (!o.cache.empty()) chart_arguments.insert(chart_arguments.end(), {"--cache", o.cache});  // unchanged charts are copied, not drawn
    const int charted = run_python_script(chart_script(paths), chart_arguments);
    if (charted == 0 && !o.quiet) fmt::print("report: {}\n", (out / "report.html").string());
    return charted;
}

// Every option before any work: a bad one must not wait for the catalogue or the GPU.
void validate(const RunOptions& o) {
    if (o.resume && o.out.empty()) throw InputError("--resume needs --out: the folder of the run to continue");
    for (const auto& [name, value] : {std::pair{"--max-noise", o.max_noise}, {"--timeout", o.timeout_s},
                                      {"--sample-ms", o.sample_ms}, {"--cpu-min-time", o.cpu_min_time_s}})
        if (!std::isfinite(value) || value <= 0) throw InputError(fmt::format("{} must be a positive number, got {}", name, value));
    if (!o.aa.empty()) filter_pattern("--aa", o.aa);
}

struct RunInputs {
    DataPaths paths;
    Catalogue catalogue;
    std::map<std::string, std::string> baselines;  // --baseline per family
};

// The results to add to: empty, or with --resume what the folder's run finished.
RunResults start_results(const RunOptions& o, const std::filesystem::path& out, const GlInfo& info) {
    RunResults results;
    if (!o.resume || !std::filesystem::exists(out / "results.json")) return results;
    results = read_results(out);
    if (results.context.gl_renderer != info.renderer)
        throw InputError(fmt::format("{}: was measured on '{}', this is '{}'; --resume needs the same device", out.string(),
                                     results.context.gl_renderer, info.renderer));
    fmt::print(stderr, "resuming {}: {} cases already measured\n", out.string(), results.cases.size());
    for (auto& c : results.cases) c.reused = true;
    return results;
}

RunSettings runner_settings(const RunOptions& o, const std::filesystem::path& out) {
    RunSettings settings;
    settings.sampling.stopping = {.max_noise = o.max_noise, .min_samples = o.min_samples, .timeout_s = o.timeout_s};
    settings.sampling.sample_target_s = o.sample_ms * 1e-3;
    settings.sampling.seed = o.seed;
    settings.sampling.visits = o.visits;
    settings.aa_groups = o.aa.empty() ? std::nullopt : std::optional(filter_pattern("--aa", o.aa));
    settings.cpu_min_time_s = o.cpu_min_time_s;
    settings.reference = !o.no_reference;
    if (const auto images = o.images.folder(out)) settings.images = *images;
    settings.cache = o.cache;
    settings.force = o.force;
    settings.shader_clock = o.shader_clock;
    return settings;
}

// The EGL context the run measures in has no debug bit.
ContextOptions measuring_options(const CommonOptions& common) {
    ContextOptions context_opts = context_options(common);
    context_opts.synchronous_debug_output = false;
    context_opts.debug_context = false;
    return context_opts;
}

// The device EGL gave: said, and refused where --require-hardware asks for a hardware GPU.
void check_device(const GlInfo& info, const RunOptions& o) {
    print_passed_over(info);
    if (o.require_hardware)
        if (const std::string refusal = hardware_refusal(info); !refusal.empty()) throw DeviceError(refusal);
    if (const std::string warning = software_renderer_warning(info); !warning.empty()) fmt::print(stderr, "{}\n", warning);
}

Sweep measured_sweep(const Catalogue& catalogue, const GlInfo& info, const SweepOptions& sweep_opts) {
    Sweep sweep = expand_sweep(catalogue, info.limits, sweep_opts);
    for (const auto& s : sweep.skipped) fmt::print(stderr, "skipped {}: {}\n", s.id, s.reason);
    if (sweep.cases.empty()) throw InputError("the sweep has no cases: check --filter, --family, --axis and --shard");
    return sweep;
}

EndDetail end_detail(const RunOptions& o) {
    return o.quiet ? EndDetail::findings_only : o.verbose ? EndDetail::verbose : EndDetail::normal;
}

// The run's end: the history judges it, the findings and the analysis are
// made once, and everything is written, printed and charted from them.
int finish_run(RunResults& results, const RunOptions& o, const RunInputs& in, const SweepRunner& runner, const std::filesystem::path& out) {
    record_runner(results.context, runner);
    results.context.machine.end = load_record(machine_load());
    const std::exception_ptr history_failure =
        with_history(o.history, out, results, [&] { add_findings(out, results, in.catalogue, in.baselines); });
    results.analysis = analyse_run(results);
    write_results(out, results);
    print_run_end(results, end_detail(o), runner.accounting(), out);
    const int charted = o.no_chart ? 0 : draw_report(in.paths, out, o);
    if (!history_failure) return charted;
    fmt::print(stderr, "{} is written; this run is not in the history\n", (out / "results.json").string());
    std::rethrow_exception(history_failure);
}

int run(const CommonOptions& common, RunOptions o) {
    o.max_noise = parse_fraction("--max-noise", o.max_noise_text);
    validate(o);
    const ScheduledShard shard = resolve_shard(o.shard, environment_variable);
    const SweepOptions sweep_opts = sweep_options(o, shard.shard);
    RunInputs in{.paths = data_paths(common.data_root), .catalogue = load_catalogue(common)};
    check_family(in.catalogue, o.family);
    in.baselines = baseline_choices(in.catalogue, o.baselines);
    if (o.list) return list_cases(in.catalogue, sweep_opts, shard);
    const std::vector<DriverSetting> driver_threads = turn_off_driver_threads();
    GlContext context(measuring_options(common));
    check_device(context.info(), o);
    const Sweep sweep = measured_sweep(in.catalogue, context.info(), sweep_opts);
    const std::filesystem::path out = o.out.empty() ? default_out(context.info()) : std::filesystem::path(o.out);
    const FileLock folder_lock = lock_results_folder(out, o.wait);
    const FileLock device_lock = lock_device(context.info().renderer + " on " + context.info().device_name);
    RunResults results = start_results(o, out, context.info());
    results.context = run_context(context.info(), o, shard, common);
    results.context.skipped = sweep.skipped;
    results.context.scene_files = scene_file_hashes(in.catalogue, sweep);
    results.context.measuring = measuring_json(context.info(), driver_threads);
    SweepRunner runner(context, in.catalogue, in.paths, runner_settings(o, out));
    Snapshots snapshots(out, runner);
    runner.run(sweep, results, {.progress = ProgressLine(), .group_finished = std::ref(snapshots)});
    return finish_run(results, o, in, runner, out);
}

}  // namespace

Command add_run(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("run", "measure a sweep of variants: GPU timer queries and Google Benchmark, to a precision target");
    auto o = std::make_shared<RunOptions>();
    sub->add_option("--filter", o->filter, "regex on case ids (variant@scene/axis=value...)");
    sub->add_option("--family", o->family, "only this family's variants (see `litbench list`)");
    sub->add_option("--axis", o->axes,
                    "override an axis (lights, size, tessellation, or a parameter): name=v1,v2, nvbench's name=[start:stop:step] "
                    "(stop included) or name[pow2]=[0:6]");
    sub->add_option("--set", o->sets, "fix an axis to one value: name=value");
    sub->add_option("--size", o->size, "WIDTHxHEIGHT unless a size axis says otherwise")->capture_default_str();
    sub->add_option("--max-noise", o->max_noise_text,
                    "precision target, 0.02 or 2%: a group stops once the 95% confidence interval of each member's ratio to "
                    "the baseline (of the median time, for a group of one) has a half-width of at most this fraction "
                    "(nvbench's option bounds the relative standard deviation instead)")
        ->capture_default_str();
    sub->add_option("--min-samples", o->min_samples, "samples before stopping")->capture_default_str()->check(CLI::Range(6, 1000000));
    sub->add_option("--timeout", o->timeout_s, "seconds of measuring per variant before it is flagged noisy")->capture_default_str();
    sub->add_option("--sample-ms", o->sample_ms,
                    "target duration of one sample: frames shorter than this are batched, a power of two per batch, the same for "
                    "a whole group")
        ->capture_default_str();
    sub->add_option("--cpu-min-time", o->cpu_min_time_s, "Google Benchmark's minimum time per case, seconds")->capture_default_str();
    sub->add_option("--seed", o->seed, "seed of the interleaving shuffle")->capture_default_str();
    sub->add_option("--visits", o->visits, "measure each group in this many visits spread over the run")
        ->capture_default_str()
        ->check(CLI::Range(1, 100));
    sub->add_option("--aa", o->aa,
                    "A/A self-test: groups whose baseline id matches this regex also measure a byte-identical copy of it");
    sub->add_option("--shard", o->shard,
                    "run share i of n (1-based), e.g. 2/4; auto reads GitLab's or Slurm's array variables, auto/N Kubernetes' "
                    "JOB_COMPLETION_INDEX")
        ->capture_default_str();
    sub->add_option("--out", o->out, "results folder (default results/<date>-<device>/)");
    sub->add_flag("--wait", o->wait, "wait for another run writing into --out, instead of exiting");
    sub->add_flag("--resume", o->resume, "continue an interrupted run in --out, keeping what it finished");
    sub->add_flag("--no-reference", o->no_reference, "skip scoring against the float64 reference");
    sub->add_option("--cache", o->cache, "where measurements are kept for reuse (empty: no cache)")->capture_default_str();
    add_history_option(sub, o->history, "to judge this run's machine state and ratios against, and to add the run to");
    sub->add_flag("--force", o->force, "measure every case again, even when its inputs are unchanged");
    sub->add_flag("--shader-clock", o->shader_clock,
                  "also clock the lighting code (GL_ARB_shader_clock) in an instrumented build of each program, and validate it");
    sub->add_flag("--require-hardware", o->require_hardware,
                  "exit 1 unless a hardware GPU gives the context, naming every EGL device tried and why it was not taken");
    sub->add_flag("--no-chart", o->no_chart, "do not draw the charts and report.html at the end");
    sub->add_flag("--list", o->list, "print the ids of the cases the sweep (or --shard) would measure, and exit; no GL context");
    add_images_option(sub, o->images, "each case's PNG, EXR and heatmap against the reference", "OUT");
    sub->add_option("--baseline", o->baselines,
                    "take a family's findings against this variant instead of each group's baseline (one per family, repeatable)");
    auto* verbose = sub->add_flag("--verbose", o->verbose, "end with every group's table and the time accounting, then the findings");
    sub->add_flag("--quiet", o->quiet, "end with the findings only, one line per family")->excludes(verbose);
    return {sub, [&common, o] { return run(common, *o); }};
}

}  // namespace litbench::cli
