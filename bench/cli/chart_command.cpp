// `litbench chart DIR`: the findings of a results folder (computed here, from
// its results, the catalogue's relations and the stress.json beside it, and
// stored into its results.json), then its charts and report.html drawn by
// bench/report/charts.py. Its exit code is litbench's (2: malformed results).
#include <filesystem>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "report/python_script.hpp"

namespace litbench::cli {

Command add_chart(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("chart", "draw a results folder's charts (DIR/charts/, PNG and SVG) and DIR/report.html");
    struct Options {
        std::string folder, cache;
        std::vector<std::string> baselines;
    };
    auto o = std::make_shared<Options>();
    sub->add_option("DIR", o->folder, "results folder holding results.json (and images/ from run --images)")->required();
    sub->add_option("--cache", o->cache, "copy charts whose inputs are unchanged from CACHE/charts/ instead of drawing them (run uses its --cache)");
    sub->add_option("--baseline", o->baselines,
                    "take a family's findings against this variant instead of each group's baseline (one per family, repeatable)");
    return {sub, [&common, o] {
                const std::filesystem::path folder = o->folder;
                const Catalogue catalogue = load_catalogue(common);
                RunResults results = read_results(folder);
                add_findings(folder, results, catalogue, baseline_choices(catalogue, o->baselines));
                results.analysis = analyse_run(results);
                write_results(folder, results);
                std::vector<std::string> arguments = {o->folder};
                if (!o->cache.empty()) arguments.insert(arguments.end(), {"--cache", o->cache});
                const int code = run_python_script(chart_script(data_paths(common.data_root)), arguments);
                if (code == 0) fmt::print("{}\n", (folder / "report.html").string());
                return code;
            }};
}

}  // namespace litbench::cli
