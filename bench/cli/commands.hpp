#pragma once
// Subcommands: each adds itself to the CLI11 app and returns the action to
// run once parsing succeeded. The actions throw; main() catches once.
#include <functional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "gl/context.hpp"

#include "spec/catalogue.hpp"
#include "sweep/sweep_arguments.hpp"

namespace litbench::cli {

struct CommonOptions {
    std::string data_root;                  // --data
    std::string device;                     // --device
    std::vector<std::string> variant_dirs;  // --variants: extra folders of variant files
    std::string max_memory;                 // --max-memory; empty: default_memory_budget()
};

// The GL context the common options ask for: --device and --max-memory.
ContextOptions context_options(const CommonOptions& common);

struct Command {
    CLI::App* parsed;          // the subcommand, to see whether it was given
    std::function<int()> run;  // returns the exit code
};

Command add_info(CLI::App& app, const CommonOptions& common);
Command add_render(CLI::App& app, const CommonOptions& common);
Command add_list(CLI::App& app, const CommonOptions& common);
Command add_check(CLI::App& app, const CommonOptions& common);
Command add_diff(CLI::App& app, const CommonOptions& common);
Command add_view(CLI::App& app, const CommonOptions& common);
Command add_run(CLI::App& app, const CommonOptions& common);
Command add_compare(CLI::App& app, const CommonOptions& common);
Command add_merge(CLI::App& app, const CommonOptions& common);
Command add_chart(CLI::App& app, const CommonOptions& common);
Command add_stress(CLI::App& app, const CommonOptions& common);
Command add_export(CLI::App& app, const CommonOptions& common);

// The catalogue as the common options ask for it: the data root plus --variants folders.
Catalogue load_catalogue(const CommonOptions& common);

// When and with what a result was made: date, litbench version and commit, GL and EGL identity.
nlohmann::json device_context(const GlInfo& info);

}  // namespace litbench::cli
