// `litbench chart DIR`: the charts and report.html of a results folder, drawn
// by bench/report/charts.py. Its exit code is litbench's (2: malformed results).
#include <filesystem>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "report/python_script.hpp"

namespace litbench::cli {

Command add_chart(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("chart", "draw a results folder's charts (DIR/charts/, PNG and SVG) and DIR/report.html");
    auto folder = std::make_shared<std::string>();
    sub->add_option("DIR", *folder, "results folder holding results.json (and images/ from run --images)")->required();
    return {sub, [&common, folder] {
                const int code = run_python_script(chart_script(data_paths(common.data_root)), {*folder});
                if (code == 0) fmt::print("{}\n", (std::filesystem::path(*folder) / "report.html").string());
                return code;
            }};
}

}  // namespace litbench::cli
