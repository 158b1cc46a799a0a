#include <chrono>
#include <ctime>
#include <optional>

#include <fmt/chrono.h>
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "core/build_info.hpp"
#include "core/error.hpp"
#include "core/nearest.hpp"
#include "core/parse.hpp"
#include "draw/light_upload.hpp"
#include "history/run_history.hpp"
#include "results/recommend.hpp"

namespace litbench::cli {

Catalogue load_catalogue(const CommonOptions& common) {
    std::vector<std::filesystem::path> extra(common.variant_dirs.begin(), common.variant_dirs.end());
    return litbench::load_catalogue(data_paths(common.data_root), extra);
}

ContextOptions context_options(const CommonOptions& common) {
    ContextOptions options{.device = common.device};
    if (!common.max_memory.empty()) options.memory_budget_bytes = parse_bytes("--max-memory", common.max_memory);
    return options;
}

void print_passed_over(const GlInfo& info) {
    for (const std::string& p : info.passed_over) fmt::print(stderr, "passed over {}\n", p);
}

std::optional<std::filesystem::path> ImagesOption::folder(const std::filesystem::path& results_folder) const {
    if (option->count() == 0) return std::nullopt;
    return dir.empty() ? results_folder / "images" : std::filesystem::path(dir);
}

void add_images_option(CLI::App* sub, ImagesOption& images, const std::string& what, const std::string& default_folder) {
    images.option = sub->add_option("--images", images.dir, fmt::format("write {} into DIR (default {}/images)", what, default_folder))
                        ->expected(0, 1)
                        ->type_name("[DIR]");
}

void check_family(const Catalogue& catalogue, const std::string& family) {
    const auto families = catalogue.families();
    if (family.empty() || std::ranges::find(families, family) != families.end()) return;
    throw InputError(fmt::format("unknown family '{}'{}; families: {}", family, did_you_mean(family, families), fmt::join(families, ", ")));
}

std::map<std::string, std::string> baseline_choices(const Catalogue& catalogue, const std::vector<std::string>& variant_ids) {
    std::map<std::string, std::string> chosen;
    for (const std::string& id : variant_ids) {
        const VariantSpec& v = catalogue.variant(id);
        if (const auto [it, inserted] = chosen.try_emplace(v.family, id); !inserted)
            throw InputError(fmt::format("--baseline {} and --baseline {}: one per family ({})", it->second, id, v.family));
    }
    return chosen;
}

void add_history_option(CLI::App* sub, std::string& file, const std::string& what) {
    sub->add_option("--history", file, fmt::format("the history database {} (empty: no history)", what))
        ->envname("LITBENCH_HISTORY")
        ->capture_default_str();
}

HistoryStore existing_history(const std::string& file) {
    if (file.empty() || !std::filesystem::exists(file))
        throw InputError(fmt::format("{}: no history there (`litbench run` writes one, `litbench history import DIR...` fills one from "
                                     "results folders)",
                                     file.empty() ? "''" : file));
    return HistoryStore(file);
}

void unless_history_failed(std::exception_ptr& failure, const std::function<void()>& step) {
    if (failure) return;
    try {
        step();
    } catch (const HistoryError&) {
        failure = std::current_exception();
    }
}

std::exception_ptr with_history(const std::string& file, const std::filesystem::path& out, RunResults& results,
                                const std::function<void()>& findings) {
    std::exception_ptr failure;
    std::optional<HistoryStore> history;
    const auto start = std::chrono::steady_clock::now();
    unless_history_failed(failure, [&] {
        if (file.empty()) return;
        history.emplace(file);
        judge_against_history(*history, results);
    });
    findings();
    unless_history_failed(failure, [&] {
        if (history && history->append(results, out.string())) results.context.history["trends"] = history_trends(*history, results);
    });
    // What the history costs a run, findings included (docs/history.md). Inside
    // "history", which the run's key in the history leaves out, as it must:
    // this is known only after the run was stored.
    if (results.context.history.is_object())
        results.context.history["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return failure;
}

void add_findings(const std::filesystem::path& folder, RunResults& results, const Catalogue& catalogue,
                  const std::map<std::string, std::string>& baselines) {
    results.findings = recommend_in_folder(folder, results, {.variants = &catalogue.variants(), .baselines = baselines});
}

RunContext device_context(const GlInfo& info) {
    RunContext c = build_context();
    c.date = fmt::format("{:%Y-%m-%dT%H:%M:%S}", fmt::localtime(std::time(nullptr)));
    c.gl_vendor = info.vendor, c.gl_renderer = info.renderer, c.gl_version = info.version, c.glsl_version = info.glsl_version;
    c.driver = info.version, c.egl_platform = info.platform, c.egl_device = info.device_name;
    c.software_renderer = is_software_renderer(info.device_extensions, info.renderer);
    c.light_array_vec4s = light_array_vec4s(info.limits);
    return c;
}

}  // namespace litbench::cli
