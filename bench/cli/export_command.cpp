// `litbench export --format F RESULTS [-o FILE]`: a results folder (one run,
// or shards merged) in a dashboard's own format (results/dashboard_formats.hpp).
#include <fstream>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "results/dashboard_formats.hpp"

namespace litbench::cli {

Command add_export(CLI::App& app, const CommonOptions&) {
    auto* sub = app.add_subcommand("export", "write a run's results in a dashboard's format: gbench-aggregates or bencher");
    struct Options {
        std::string format, input, out;
    };
    auto o = std::make_shared<Options>();
    sub->add_option("--format", o->format, "gbench-aggregates (Google Benchmark JSON, one entry per case) or bencher (Bencher Metric Format)")
        ->required();
    sub->add_option("RESULTS", o->input, "results folder or results.json")->required();
    sub->add_option("-o,--out", o->out, "file to write (default: standard output)");
    return {sub, [o] {
                const std::string text = dashboard_json(read_results(o->input), parse_dashboard_format(o->format)).dump(1) + "\n";
                if (o->out.empty()) {
                    fmt::print("{}", text);
                    return 0;
                }
                write_atomically(o->out, [&](const std::filesystem::path& temporary) {
                    std::ofstream out(temporary);
                    out << text;
                    if (!out.flush()) throw InputError(fmt::format("{}: cannot write", o->out));
                });
                return 0;
            }};
}

}  // namespace litbench::cli
