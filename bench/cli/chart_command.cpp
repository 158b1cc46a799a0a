// `litbench chart DIR`: the charts and report.html of a results folder, drawn
// by bench/report/charts.py. Its exit code is litbench's (2: malformed results).
#include <filesystem>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "report/python_script.hpp"

namespace litbench::cli {

Command add_chart(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("chart", "draw a results folder's charts (DIR/charts/, PNG and SVG) and DIR/report.html");
    struct Options {
        std::string folder, cache;
    };
    auto o = std::make_shared<Options>();
    sub->add_option("DIR", o->folder, "results folder holding results.json (and images/ from run --images)")->required();
    sub->add_option("--cache", o->cache, "copy charts whose inputs are unchanged from CACHE/charts/ instead of drawing them (run uses its --cache)");
    return {sub, [&common, o] {
                std::vector<std::string> arguments = {o->folder};
                if (!o->cache.empty()) arguments.insert(arguments.end(), {"--cache", o->cache});
                const int code = run_python_script(chart_script(data_paths(common.data_root)), arguments);
                if (code == 0) fmt::print("{}\n", (std::filesystem::path(o->folder) / "report.html").string());
                return code;
            }};
}

}  // namespace litbench::cli
