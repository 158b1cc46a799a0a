#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>

#include <fmt/chrono.h>
#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/table.hpp"
#include "core/error.hpp"
#include "core/folder_lock.hpp"
#include "measure/sweep_runner.hpp"
#include "report/python_script.hpp"

namespace litbench::cli {
namespace {

struct RunOptions {
    std::string filter, size = "800x600", out, shard = "1/1";
    std::vector<std::string> axes, sets;
    double max_noise = 0.01, timeout_s = 5, cpu_min_time_s = 0.05, sample_ms = 10;
    std::size_t min_samples = 10;
    std::uint32_t seed = 1;
    bool resume = false, no_reference = false, images = false, no_chart = false, force = false, wait = false;
    std::string cache = "results/.cache";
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

SweepOptions sweep_options(const RunOptions& o) {
    SweepOptions s{.filter = o.filter};
    std::tie(s.width, s.height) = size_argument(o.size);
    for (const auto& a : o.axes) add_axis_argument(a, s.axes);
    for (const auto& set : o.sets) s.sets.insert(assignment_argument(set));
    s.shard = parse_shard(o.shard);
    return s;
}

nlohmann::json run_context(const GlInfo& info, const RunOptions& o) {
    char host[256] = {};
    ::gethostname(host, sizeof host - 1);
    nlohmann::json context = device_context(info);
    context.update({{"host_name", host},
                    {"executable", "litbench"},
                    {"num_cpus", ::sysconf(_SC_NPROCESSORS_ONLN)},
                    {"library_build_type", "release"},
                    {"size", o.size},
                    {"settings",
                     {{"max_noise", o.max_noise}, {"min_samples", o.min_samples}, {"timeout_s", o.timeout_s},
                      {"sample_ms", o.sample_ms}, {"cpu_min_time_s", o.cpu_min_time_s}, {"seed", o.seed}, {"filter", o.filter},
                      {"axes", o.axes}, {"sets", o.sets}, {"shard", o.shard}, {"reference", !o.no_reference}}}});
    return context;
}

class ProgressLine {
public:
    ProgressLine() : tty_(::isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}
    void operator()(std::size_t done, std::size_t total, const std::string& current) const {
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
        const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0;
        if (!tty_) {
            if (!current.empty()) fmt::print(stderr, "[{}/{}] {} ({:.0f} s elapsed)\n", done, total, current, elapsed);
            return;
        }
        const int width = 24;
        const int filled = total ? static_cast<int>(width * done / total) : width;
        fmt::print(stderr, "\r\033[K[{:=<{}}{: <{}}] {}/{} cases  {:.0f}s  ETA {:.0f}s  {}", "", filled, "", width - filled, done,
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

void print_accounting(const RunAccounting& a) {
    const auto pct = [&](double s) { return a.total_s > 0 ? 100 * s / a.total_s : 0; };
    fmt::print("\nwall time {:.1f} s: measured frames {:.1f} s ({:.1f}%), warm-up {:.1f} s ({:.1f}%), compile {:.2f} s ({:.1f}%), "
               "timer check {:.2f} s ({:.1f}%), reference {:.1f} s ({:.1f}%), other {:.2f} s ({:.1f}%)\n",
               a.total_s, a.measured_s, pct(a.measured_s), a.warmup_s, pct(a.warmup_s), a.compile_s, pct(a.compile_s), a.timer_check_s,
               pct(a.timer_check_s), a.reference_s, pct(a.reference_s), a.other_s(), pct(a.other_s()));
}

// Every option before any work: a bad one must not wait for the catalogue or the GPU.
void validate(const RunOptions& o) {
    for (const auto& [name, value] : {std::pair{"--max-noise", o.max_noise}, {"--timeout", o.timeout_s},
                                      {"--sample-ms", o.sample_ms}, {"--cpu-min-time", o.cpu_min_time_s}})
        if (!std::isfinite(value) || value <= 0) throw InputError(fmt::format("{} must be a positive number, got {}", name, value));
}

int run(const CommonOptions& common, const RunOptions& o) {
    validate(o);
    const SweepOptions sweep_opts = sweep_options(o);
    const ContextOptions context_opts = context_options(common);
    const DataPaths paths = data_paths(common.data_root);
    const Catalogue catalogue = load_catalogue(common);
    GlContext context(context_opts);
    if (const std::string warning = software_renderer_warning(context.info()); !warning.empty()) fmt::print(stderr, "{}\n", warning);
    const Sweep sweep = expand_sweep(catalogue, context.info().limits, sweep_opts);
    for (const auto& s : sweep.skipped) fmt::print(stderr, "skipped {}: {}\n", s.id, s.reason);
    if (sweep.cases.empty()) throw InputError("the sweep has no cases: check --filter, --axis and --shard");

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
    results.context = run_context(context.info(), o);
    nlohmann::json skipped = nlohmann::json::array();
    for (const auto& s : sweep.skipped) skipped.push_back({{"id", s.id}, {"reason", s.reason}});
    results.context["skipped"] = skipped;

    RunSettings settings;
    settings.sampling.stopping = {.max_noise = o.max_noise, .min_samples = o.min_samples, .timeout_s = o.timeout_s};
    settings.sampling.sample_target_s = o.sample_ms * 1e-3;
    settings.sampling.seed = o.seed;
    settings.cpu_min_time_s = o.cpu_min_time_s;
    settings.reference = !o.no_reference;
    if (o.images) settings.images = out / "images";
    settings.cache = o.cache;
    settings.force = o.force;
    SweepRunner runner(context, catalogue, paths, settings);
    const ProgressLine progress;
    runner.run(sweep, results,
               {.progress = progress,
                .group_finished = [&](const RunResults& so_far) {
                    RunResults snapshot = so_far;
                    snapshot.context["timer"] = timer_json(runner.timer());
                    write_results(out, snapshot);
                }});
    const RunAccounting& a = runner.accounting();
    results.context["timer"] = timer_json(runner.timer());
    results.context["accounting"] = {{"total_s", a.total_s}, {"measured_s", a.measured_s}, {"warmup_s", a.warmup_s},
                                     {"compile_s", a.compile_s}, {"reference_s", a.reference_s}, {"timer_check_s", a.timer_check_s}};
    write_results(out, results);
    fmt::print("{}", summary_markdown(results));
    fmt::print("\ntimer: {} ({})\n", to_string(runner.timer().mode), runner.timer().reason);
    print_accounting(a);
    fmt::print("results: {}\n", (out / "results.json").string());
    if (o.no_chart) return 0;
    const int charted = run_python_script(chart_script(paths), {out.string()});
    if (charted == 0) fmt::print("report: {}\n", (out / "report.html").string());
    return charted;
}

}  // namespace

Command add_run(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("run", "measure a sweep of variants: GPU timer queries and Google Benchmark, to a precision target");
    auto o = std::make_shared<RunOptions>();
    sub->add_option("--filter", o->filter, "regex on case ids (variant@scene/axis=value...)");
    sub->add_option("--axis", o->axes, "override an axis: name=v1,v2 (lights, size, tessellation, or a parameter)");
    sub->add_option("--set", o->sets, "fix an axis to one value: name=value");
    sub->add_option("--size", o->size, "WIDTHxHEIGHT unless a size axis says otherwise")->capture_default_str();
    sub->add_option("--max-noise", o->max_noise, "stop when the median's 95% CI half-width is this fraction")->capture_default_str();
    sub->add_option("--min-samples", o->min_samples, "samples before stopping")->capture_default_str()->check(CLI::Range(6, 1000000));
    sub->add_option("--timeout", o->timeout_s, "seconds of measuring per variant before it is flagged noisy")->capture_default_str();
    sub->add_option("--sample-ms", o->sample_ms, "target duration of one sample (a batch of frames)")->capture_default_str();
    sub->add_option("--cpu-min-time", o->cpu_min_time_s, "Google Benchmark's minimum time per case, seconds")->capture_default_str();
    sub->add_option("--seed", o->seed, "seed of the interleaving shuffle")->capture_default_str();
    sub->add_option("--shard", o->shard, "run share i of n (1-based), e.g. 2/4")->capture_default_str();
    sub->add_option("--out", o->out, "results folder (default results/<date>-<device>/)");
    sub->add_flag("--wait", o->wait, "wait for another run writing into --out, instead of exiting");
    sub->add_flag("--resume", o->resume, "continue an interrupted run in --out, keeping what it finished");
    sub->add_flag("--no-reference", o->no_reference, "skip scoring against the float64 reference");
    sub->add_option("--cache", o->cache, "where measurements are kept for reuse (empty: no cache)")->capture_default_str();
    sub->add_flag("--force", o->force, "measure every case again, even when its inputs are unchanged");
    sub->add_flag("--no-chart", o->no_chart, "do not draw the charts and report.html at the end");
    sub->add_flag("--images", o->images, "write each case's PNG, EXR and heatmap against the reference into OUT/images/");
    return {sub, [&common, o] { return run(common, *o); }};
}

}  // namespace litbench::cli
