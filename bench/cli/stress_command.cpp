#include <cmath>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/table.hpp"
#include "core/error.hpp"
#include "core/folder_lock.hpp"
#include "results/stress_results.hpp"

namespace litbench::cli {
namespace {

std::string sci(double v) { return std::isfinite(v) ? fmt::format("{:.2e}", v) : "inf"; }

void print_scores(const StressReport& report) {
    Table table({"case", "variant", "NaN", "Inf", "max err", "at", "p99 err", "jitter px", "off edge", "verdict", "why"});
    for (const StressScore& s : report.scores) {
        const bool ran = s.verdict != StressVerdict::skipped;
        table.add({s.stress_case, s.variant, ran ? std::to_string(s.nan) : "-", ran ? std::to_string(s.inf) : "-",
                   ran ? sci(s.max_error) : "-", ran ? fmt::format("{},{}", s.max_x, s.max_y) : "-", ran ? sci(s.p99_error) : "-",
                   ran ? std::to_string(s.jitter_changed) : "-", ran ? std::to_string(s.jitter_off_edge) : "-",
                   to_string(s.verdict), s.reason});
    }
    table.print();
}

void print_summary(const StressReport& report) {
    Table table({"variant", "robust", "fragile", "broken", "skipped", "worst", "on case"});
    for (const VariantStressSummary& v : summarise_by_variant(report))
        table.add({v.variant, std::to_string(v.robust), std::to_string(v.fragile), std::to_string(v.broken),
                   std::to_string(v.skipped), to_string(v.worst), v.worst_case});
    table.print();
}

nlohmann::json stress_context(const GlInfo& info, const StressOptions& options) {
    nlohmann::json context = to_json(device_context(info));
    context.update({{"filter", options.filter}, {"cases", options.case_filter}});
    return context;
}

}  // namespace

Command add_stress(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand(
        "stress", "drive every variant through the stress cases (variants/stress/) and score each against the float64 reference");
    struct Options {
        std::string filter, family, cases, out = "results/stress";
        bool wait = false;
        ImagesOption images;
    };
    auto o = std::make_shared<Options>();
    sub->add_option("--filter", o->filter, "regex on variant ids");
    sub->add_option("--family", o->family, "only this family's variants (see `litbench list`)");
    sub->add_option("--cases", o->cases, "regex on stress case names");
    sub->add_option("--out", o->out, "folder for stress.json (rewritten after every case)")->capture_default_str();
    sub->add_flag("--wait", o->wait, "wait for another litbench writing into --out, instead of exiting");
    add_images_option(sub, o->images, "the image and reference heatmap of every variant that is not robust", "OUT");
    return {sub, [&common, o] {
                const DataPaths paths = data_paths(common.data_root);
                const Catalogue catalogue = load_catalogue(common);
                const std::vector<StressCase> cases = load_stress_cases(paths, catalogue);
                check_family(catalogue, o->family);
                StressOptions options{.filter = o->filter, .family = o->family, .case_filter = o->cases};
                options.images_dir = o->images.folder(o->out);
                // Checked before anything runs: an empty run would replace an earlier stress.json.
                if (stress_plan(catalogue, cases, options).empty())
                    throw InputError("no variant and stress case match --filter, --family and --cases");
                const FileLock folder_lock = lock_results_folder(o->out, o->wait);
                GlContext context(context_options(common));
                const nlohmann::json run_context = stress_context(context.info(), options);
                const StressReport report =
                    run_stress(context, catalogue, paths, cases, options, progress_printer(),
                               [&](const StressReport& so_far) { write_stress_results(o->out, so_far, run_context); });
                end_progress();
                print_scores(report);
                fmt::print("\nPer variant\n");
                print_summary(report);
                const std::vector<std::string> failures = expectation_failures(report, catalogue);
                for (const std::string& f : failures) fmt::print("\nEXPECTATION FAILED: {}", f);
                fmt::print("\n{} cases, {} scores, {} expectations failed; results in {}/stress.json\n", report.cases.size(),
                           report.scores.size(), failures.size(), o->out);
                return failures.empty() ? 0 : 1;
            }};
}

}  // namespace litbench::cli
