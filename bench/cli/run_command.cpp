#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <optional>
#include <set>
#include <ctime>
#include <fstream>
#include <iterator>

#include <fmt/chrono.h>
#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/table.hpp"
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

nlohmann::json load_json(const MachineLoad& load) {
    return {{"load_average", {load.load_1min, load.load_5min, load.load_15min}},
            {"cpu_mhz", load.cpu_mhz ? nlohmann::json(*load.cpu_mhz) : nlohmann::json(nullptr)}};
}

nlohmann::json run_context(const GlInfo& info, const RunOptions& o, const ScheduledShard& shard) {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    nlohmann::json context = device_context(info);
    context.update({{"host_name", host},
                    {"executable", "litbench"},
                    {"num_cpus", ::sysconf(_SC_NPROCESSORS_ONLN)},
                    {"cpu_model", cpu_model()},
                    {"library_build_type", "release"},
                    {"size", o.size},
                    {"settings",
                     {{"max_noise", o.max_noise}, {"min_samples", o.min_samples}, {"timeout_s", o.timeout_s},
                      {"sample_ms", o.sample_ms}, {"cpu_min_time_s", o.cpu_min_time_s}, {"seed", o.seed}, {"filter", o.filter}, {"family", o.family},
                      {"visits", o.visits}, {"aa", o.aa},
                      {"axes", o.axes}, {"sets", o.sets}, {"shard", to_string(shard.shard)}, {"reference", !o.no_reference}}},
                    {"shard_source", shard.source},
                    {"machine", {{"start", load_json(machine_load())}}}});
    return context;
}

// Per scene the sweep draws, a hash of its file: compare refuses runs whose scenes differ.
nlohmann::json scene_file_hashes(const Catalogue& catalogue, const Sweep& sweep) {
    nlohmann::json hashes = nlohmann::json::object();
    for (const SweepCase& c : sweep.cases) {
        const SceneSpec scene = catalogue.scene(c.request.scene);
        std::ifstream in(scene.file, std::ios::binary);
        hashes[scene.name] = fmt::format("{:016x}", fnv1a_64(std::string(std::istreambuf_iterator<char>(in), {})));
    }
    return hashes;
}

class ProgressLine {
public:
    ProgressLine() : tty_(::isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}
    void operator()(std::size_t done, std::size_t total, const std::string& current) const {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0;
        if (!tty_) {
            // A CI log has no bar to watch: each line carries the estimate the bar would show.
            if (!current.empty())
                fmt::print(stderr, "[{}/{}] {} ({:.0f} s elapsed, ETA {})\n", done, total, current, elapsed,
                           done > 0 ? fmt::format("{:.0f} s", eta) : std::string("after the first group"));
            return;
        }
        const int width = 24;
        const int filled = total ? static_cast<int>(width * done / total) : width;
        fmt::print(stderr, "\r\033[K[{:=<{}}{: <{}}] {}/{} steps  {:.0f}s  ETA {:.0f}s  {}", "", filled, "", width - filled, done,
                   total, elapsed, eta, current);
        if (current.empty()) fmt::print(stderr, "\r\033[K");
    }

private:
    bool tty_;
    std::chrono::steady_clock::time_point start_;
};

nlohmann::json timer_json(const TimerDecision& timer) {
    return {{"mode", to_string(timer.mode)}, {"agreement", timer.agreement}, {"reason", timer.reason}};
}

// How the context measured: without the debug bit, with the drivers' threads off.
nlohmann::json measuring_json(const GlInfo& info, const std::vector<DriverSetting>& driver_threads) {
    nlohmann::json threads = nlohmann::json::object();
    for (const DriverSetting& d : driver_threads) threads[d.name] = {{"value", d.value}, {"before", d.before}};
    return {{"debug_context", info.debug_context}, {"driver_threads", threads}};
}

nlohmann::json anchor_json(const AnchorSummary& a) {
    return {{"hash", a.hash}, {"median_ns", a.median_ns}, {"ci_low_ns", a.ci.low}, {"ci_high_ns", a.ci.high}};
}

nlohmann::json self_test_json(const SelfTest& t) {
    return {{"pairs", t.pairs}, {"called_different", t.called_different}, {"worst", t.worst}};
}

void print_accounting(const RunAccounting& a) {
    const auto pct = [&](double s) { return a.total_s > 0 ? 100 * s / a.total_s : 0; };
    fmt::print("\nwall time {:.1f} s: measured frames {:.1f} s ({:.1f}%), warm-up {:.1f} s ({:.1f}%), compile {:.2f} s ({:.1f}%), "
               "timer check {:.2f} s ({:.1f}%), reference {:.1f} s ({:.1f}%), images {:.1f} s ({:.1f}%), counting {:.2f} s ({:.1f}%), "
               "static mix {:.2f} s ({:.1f}%), other {:.2f} s ({:.1f}%)\n",
               a.total_s, a.measured_s, pct(a.measured_s), a.warmup_s, pct(a.warmup_s), a.compile_s, pct(a.compile_s), a.timer_check_s,
               pct(a.timer_check_s), a.reference_s, pct(a.reference_s), a.images_s, pct(a.images_s), a.counting.pipeline_s,
               pct(a.counting.pipeline_s), a.counting.static_mix_s, pct(a.counting.static_mix_s), a.other_s(), pct(a.other_s()));
    if (a.counting.clock_s > 0) fmt::print("shader clock's instrumented frames {:.2f} s ({:.1f}%)\n", a.counting.clock_s, pct(a.counting.clock_s));
}

// Printed once under the findings: what their columns mean (the report's names).
constexpr const char* findings_legend =
    "legend: ratio = time over the baseline's (vs ...), the estimate of paired blocks over visits with its 95% CI, or chosen among m members "
    "the 1 - 5%/m CI that all m hold together (Bonferroni); FASTER or SLOWER: the CI "
    "excludes 1 and the change is over the floor; SAME: equivalent within the floor (its 90% CI inside it); UNSURE: neither; ref p99 and "
    "max = error against the float64 reference; stress = the worst `litbench stress` verdict; `--verbose` prints every group's table";

// The run against the device's history: a state that differs is a warning,
// with the ratios it moved outside their across-run intervals.
void print_machine_state(const RunResults& results) {
    const nlohmann::json state = recorded_machine_state(results);
    if (state.value("runs", 0) == 0) return;
    const auto marked = std::ranges::count_if(results.cases, [](const CaseResult& c) { return c.across.in_machine_state; });
    if (!state.value("differs", false)) return fmt::print("history: {}, within its spread\n", state.value("line", ""));
    fmt::print("warning: {}: its state differs from its history; {} ratios outside their interval over earlier runs are "
               "marked as measured in that machine state\n",
               state.value("line", ""), marked);
}

// What a reader must know before trusting the numbers: cases that ran out of
// time, a machine that was busy or changed speed, and the clock that measured.
void print_warnings(const RunResults& results, const RunOptions& o, const TimerDecision& timer, const CalibrationFacts& calibration) {
    std::size_t measured = 0, timed_out = 0;
    for (const CaseResult& c : results.cases)
        if (!c.reused) ++measured, timed_out += c.stop_reason == StopReason::timed_out;
    if (timed_out > 0)
        fmt::print("warning: {} of {} measured cases timed out (--timeout {} s) before reaching --max-noise {}: their intervals are wider\n",
                   timed_out == measured ? "all" : std::to_string(timed_out), measured, o.timeout_s, o.max_noise_text);
    const nlohmann::json machine = results.context.value("machine", nlohmann::json::object());
    const double cpus = results.context.value("num_cpus", 1.0);
    const auto load = [&](const char* when) { return machine.contains(when) ? machine[when]["load_average"][0].get<double>() : 0.0; };
    const auto mhz = [&](const char* when) {
        return machine.contains(when) && machine[when]["cpu_mhz"].is_number() ? fmt::format("{:.0f} MHz", machine[when]["cpu_mhz"].get<double>())
                                                                               : std::string("unknown");
    };
    // The run itself adds up to about one CPU's load; more than half the others busy before it started is someone else.
    if (load("start") > 0.5 * cpus)
        fmt::print("warning: the machine was busy: load average {:.2f} at the start, {:.2f} at the end, on {} CPUs; CPU clock {} at the start, {} at the end\n",
                   load("start"), load("end"), cpus, mhz("start"), mhz("end"));
    if (measured > 0 && !timer.reason.empty()) fmt::print("clock: {} ({})\n", to_string(timer.mode), timer.reason);
    for (const std::string& line : calibration_warnings(calibration)) fmt::print("warning: {}\n", line);
    print_machine_state(results);
}

void print_findings(const RunResults& results) {
    for (const Finding& f : results.findings) fmt::print("{}\n", finding_line(f));
}

// The end of a run: the findings first; the tables only when asked for.
void print_end(const RunResults& results, const RunOptions& o, const SweepRunner& runner, const std::filesystem::path& out) {
    if (o.quiet) return print_findings(results);
    if (o.verbose) {
        fmt::print("{}", group_tables_markdown(results));
        print_accounting(runner.accounting());
        fmt::print("\n");
    }
    fmt::print("Findings, one line per family (the report has the details):\n");
    print_findings(results);
    fmt::print("{}\n", findings_legend);
    print_warnings(results, o, runner.timer(), runner.calibration());
    const auto reused = std::ranges::count_if(results.cases, [](const CaseResult& c) { return c.reused; });
    if (reused > 0)
        fmt::print("{} of {} reused (unchanged inputs, from the results cache or --resume; --force measures them again)\n", reused,
                   results.cases.size());
    if (const SelfTest aa = self_test(results.cases); aa.pairs > 0)
        fmt::print("A/A self-test: {} of {} identical pairs called different (95% CI excludes 1), worst |ratio - 1| {:.1f}%\n",
                   aa.called_different, aa.pairs, 100 * aa.worst);
    fmt::print("results: {}\n", (out / "results.json").string());
}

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
}

int run(const CommonOptions& common, RunOptions o) {
    o.max_noise = parse_fraction("--max-noise", o.max_noise_text);
    validate(o);
    const std::optional<std::regex> aa_groups = o.aa.empty() ? std::nullopt : std::optional(filter_pattern("--aa", o.aa));
    const ScheduledShard shard = resolve_shard(o.shard, environment_variable);
    const SweepOptions sweep_opts = sweep_options(o, shard.shard);
    ContextOptions context_opts = context_options(common);
    context_opts.synchronous_debug_output = false;
    context_opts.debug_context = false;
    const DataPaths paths = data_paths(common.data_root);
    const Catalogue catalogue = load_catalogue(common);
    check_family(catalogue, o.family);
    const auto baselines = baseline_choices(catalogue, o.baselines);
    if (o.list) return list_cases(catalogue, sweep_opts, shard);
    const std::vector<DriverSetting> driver_threads = turn_off_driver_threads();
    GlContext context(context_opts);
    print_passed_over(context.info());
    if (o.require_hardware)
        if (const std::string refusal = hardware_refusal(context.info()); !refusal.empty()) throw DeviceError(refusal);
    if (const std::string warning = software_renderer_warning(context.info()); !warning.empty()) fmt::print(stderr, "{}\n", warning);
    const Sweep sweep = expand_sweep(catalogue, context.info().limits, sweep_opts);
    for (const auto& s : sweep.skipped) fmt::print(stderr, "skipped {}: {}\n", s.id, s.reason);
    if (sweep.cases.empty()) throw InputError("the sweep has no cases: check --filter, --family, --axis and --shard");

    const std::filesystem::path out = o.out.empty() ? default_out(context.info()) : std::filesystem::path(o.out);
    const FileLock folder_lock = lock_results_folder(out, o.wait);
    const FileLock device_lock = lock_device(context.info().renderer + " on " + context.info().device_name);
    RunResults results;
    if (o.resume && std::filesystem::exists(out / "results.json")) {
        results = read_results(out);
        if (results.context.value("gl_renderer", "") != context.info().renderer)
            throw InputError(fmt::format("{}: was measured on '{}', this is '{}'; --resume needs the same device", out.string(),
                                         results.context.value("gl_renderer", ""), context.info().renderer));
        fmt::print(stderr, "resuming {}: {} cases already measured\n", out.string(), results.cases.size());
        for (auto& c : results.cases) c.reused = true;
    }
    results.context = run_context(context.info(), o, shard);
    nlohmann::json skipped = nlohmann::json::array();
    for (const auto& s : sweep.skipped) skipped.push_back({{"id", s.id}, {"reason", s.reason}});
    results.context["skipped"] = skipped;
    results.context["scene_files"] = scene_file_hashes(catalogue, sweep);
    results.context["measuring"] = measuring_json(context.info(), driver_threads);

    RunSettings settings;
    settings.sampling.stopping = {.max_noise = o.max_noise, .min_samples = o.min_samples, .timeout_s = o.timeout_s};
    settings.sampling.sample_target_s = o.sample_ms * 1e-3;
    settings.sampling.seed = o.seed;
    settings.sampling.visits = o.visits;
    settings.aa_groups = aa_groups;
    settings.cpu_min_time_s = o.cpu_min_time_s;
    settings.reference = !o.no_reference;
    if (const auto images = o.images.folder(out)) settings.images = *images;
    settings.cache = o.cache;
    settings.force = o.force;
    settings.shader_clock = o.shader_clock;
    SweepRunner runner(context, catalogue, paths, settings);
    const ProgressLine progress;
    using steady = std::chrono::steady_clock;
    std::optional<steady::time_point> next_snapshot;
    runner.run(sweep, results,
               {.progress = progress,
                .group_finished = [&](const RunResults& so_far) {
                    // For --resume after a crash. Each costs more as the
                    // results grow (0.4 s at the end of the main job's run),
                    // so the next waits 100 times as long as this one took
                    // (and at least 5 s): snapshots stay under 1% of the run.
                    const auto start = steady::now();
                    if (next_snapshot && start < *next_snapshot) return;
                    RunResults snapshot = so_far;
                    snapshot.context["timer"] = timer_json(runner.timer());
                    snapshot.context["anchor"] = anchor_json(runner.anchor());
                    snapshot.context["self_test"] = self_test_json(self_test(snapshot.cases));
                    write_results_json(out, snapshot);
                    next_snapshot = steady::now() + std::max<steady::duration>(std::chrono::seconds(5), 100 * (steady::now() - start));
                }});
    const RunAccounting& a = runner.accounting();
    results.context["timer"] = timer_json(runner.timer());
    results.context["anchor"] = anchor_json(runner.anchor());
    results.context["calibration"] = to_json(runner.calibration());
    const SelfTest aa = self_test(results.cases);
    results.context["self_test"] = self_test_json(aa);
    results.context["accounting"] = {{"total_s", a.total_s}, {"measured_s", a.measured_s}, {"warmup_s", a.warmup_s},
                                     {"compile_s", a.compile_s}, {"reference_s", a.reference_s}, {"images_s", a.images_s},
                                     {"timer_check_s", a.timer_check_s}, {"counting_s", a.counting.pipeline_s},
                                     {"static_mix_s", a.counting.static_mix_s}, {"shader_clock_s", a.counting.clock_s}};
    results.context["machine"]["end"] = load_json(machine_load());
    const std::exception_ptr history_failure =
        with_history(o.history, out, results, [&] { add_findings(out, results, catalogue, baselines); });
    write_results(out, results);
    print_end(results, o, runner, out);
    const int charted = o.no_chart ? 0 : draw_report(paths, out, o);
    if (!history_failure) return charted;
    fmt::print(stderr, "{} is written; this run is not in the history\n", (out / "results.json").string());
    std::rethrow_exception(history_failure);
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
