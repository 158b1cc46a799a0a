#pragma once
// Subcommands: each adds itself to the CLI11 app and returns the action to
// run once parsing succeeded. The actions throw; main() catches once.
#include <filesystem>
#include <exception>
#include <functional>
#include <map>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "gl/context.hpp"
#include "history/history_store.hpp"
#include "results/run_results.hpp"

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
// On stderr: each EGL device the walk tried before the one it took, and why.
void print_passed_over(const GlInfo& info);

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
Command add_history(CLI::App& app, const CommonOptions& common);

// Where run, merge, compare and history find the history by default.
inline constexpr const char* default_history_file = "results/history.sqlite";
// --history PATH on a subcommand: empty turns the history off.
void add_history_option(CLI::App* sub, std::string& file, const std::string& what);
// The history at `file` for reading; InputError when there is none.
HistoryStore existing_history(const std::string& file);

// A run or merge writes its results whatever happens to the history: a
// HistoryError from `step` is kept in `failure`, the later steps skipped, and
// rethrown by the caller once the results are on disk.
void unless_history_failed(std::exception_ptr& failure, const std::function<void()>& step);

// run's history: the run judged against it, its findings (which use the
// across-run intervals) computed by `findings`, and the run stored into `file`
// (none when empty). A HistoryError is returned, not thrown: the results are
// written first.
std::exception_ptr with_history(const std::string& file, const std::filesystem::path& out, RunResults& results,
                                const std::function<void()>& findings);

// The catalogue as the common options ask for it: the data root plus --variants folders.
Catalogue load_catalogue(const CommonOptions& common);

// InputError naming the families unless `family` is one of the catalogue's ("did you mean" for a typo).
void check_family(const Catalogue& catalogue, const std::string& family);

// --images [DIR], the same in run, check and stress: write what `what` says
// into DIR, by default into images/ beside the command's results.
struct ImagesOption {
    CLI::Option* option = nullptr;
    std::string dir;
    // Where to write, or nothing when --images was not given.
    std::optional<std::filesystem::path> folder(const std::filesystem::path& results_folder) const;
};
void add_images_option(CLI::App* sub, ImagesOption& images, const std::string& what, const std::string& default_folder);

// --baseline VARIANT (repeatable): per family, the member its findings are
// taken against instead of each group's baseline; InputError for an unknown id.
std::map<std::string, std::string> baseline_choices(const Catalogue& catalogue, const std::vector<std::string>& variant_ids);

// The findings of `results` (recommend(), with the stress.json in `folder` if any), stored into them.
void add_findings(const std::filesystem::path& folder, RunResults& results, const Catalogue& catalogue,
                  const std::map<std::string, std::string>& baselines);

// When and with what a result was made: date, litbench version and commit, GL and EGL identity.
RunContext device_context(const GlInfo& info);

}  // namespace litbench::cli
