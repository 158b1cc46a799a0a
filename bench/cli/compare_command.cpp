#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "cli/table.hpp"
#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "history/run_history.hpp"
#include "report/python_script.hpp"
#include "results/compare_runs.hpp"

namespace litbench::cli {
namespace {

// "run1", "run1/" and "run1/results.json" all name the folder run1.
std::filesystem::path results_folder(const std::string& folder_or_file) {
    const auto path = std::filesystem::absolute(folder_or_file).lexically_normal();
    const auto folder = std::filesystem::is_directory(path) ? path : path.parent_path();
    return folder.has_filename() ? folder : folder.parent_path();
}

void write_comparison_json(const std::string& path, const RunComparison& cmp, const std::string& before, const std::string& after);

// Numbers from runs set up differently differ for that reason: refused unless allowed, and then each difference is named.
void check_comparable(const std::vector<RunDifference>& differences, bool allowed) {
    std::vector<std::string> named;
    for (const RunDifference& d : differences) named.push_back(fmt::format("{} ({} before, {} after)", d.what, d.before, d.after));
    if (named.empty()) return;
    if (!allowed)
        throw InputError(fmt::format("the runs differ in {}; --allow-different compares them anyway", fmt::join(named, ", ")));
    for (const std::string& n : named) fmt::print("allowed difference: {}\n", n);
}

// One line, not one per benchmark: a run over more of the catalogue adds dozens.
void print_only_in(const std::string& run, const std::vector<std::string>& ids) {
    if (ids.empty()) return;
    const std::size_t shown = std::min<std::size_t>(ids.size(), 3);
    fmt::print("{} benchmarks only in {} (not compared): {}{}\n", ids.size(), run,
               fmt::join(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(shown), ", "), ids.size() > shown ? ", ..." : "");
}

// AFTER/compare-vs-<BEFORE's folder name>.png and .svg, drawn from the
// verdicts written beside them as .json; returns the script's exit code.
int chart_comparison(const CommonOptions& common, const std::string& before, const std::string& after, const RunComparison& cmp) {
    const auto stem = results_folder(after) / ("compare-vs-" + results_folder(before).filename().string());
    const std::string verdicts = stem.string() + ".json";
    write_comparison_json(verdicts, cmp, before, after);
    const int code = run_python_script(chart_script(data_paths(common.data_root)), {"--compare", verdicts, "--out", stem.string()});
    if (code == 0) fmt::print("chart: {}.png\n", stem.string());
    return code;
}

// SAME says within what: the margin of its equivalence test.
std::string verdict_text(const BenchmarkComparison& c) {
    if (c.verdict != Verdict::same) return to_string(c.verdict);
    return fmt::format("SAME ±{:.3g}%", 100 * c.margin);
}

// Judging on ratios cancels the machine; its movement is still worth knowing.
void print_machine_movement(const RunComparison& cmp, const HistorySpreads& history) {
    if (!history.anchor_floor.empty() || !history.time_floor.empty())
        fmt::print("floors: from the history's between-run spread for {} cases on the anchor basis, {} on time, else {:.0f}%\n",
                   history.anchor_floor.size(), history.time_floor.size(), 100 * CompareSettings{}.machine_floor);
    if (!cmp.machine_event.empty()) fmt::print("{}: no case gets a verdict\n", cmp.machine_event);
    if (const auto n = std::ranges::count(cmp.common, Basis::sibling, &BenchmarkComparison::basis); n > 0)
        fmt::print("sibling = ratio to the member of its group of most like cost whose GLSL both runs share, for a baseline "
                   "and where the baseline's GLSL changed ({} of the cases; --json names each one's member)\n", n);
    if (cmp.anchor_before_ns <= 0 || cmp.anchor_after_ns <= 0) {
        fmt::print("basis: baseline = ratio to the group's baseline, anchor = relative to the anchor workload, time = absolute\n");
        return;
    }
    fmt::print("machine: the anchor took {:.3f} ms before and {:.3f} ms after (x{:.3f}){}\n", cmp.anchor_before_ns * 1e-6,
               cmp.anchor_after_ns * 1e-6, cmp.anchor_after_ns / cmp.anchor_before_ns,
               cmp.anchors_match ? "" : "; the anchors differ, so no verdict used them");
    if (!cmp.machine_warning.empty()) fmt::print("{}\n", cmp.machine_warning);
}

// Why the exit status is what it is: the 95% calls, and which of them hold for the comparison as a whole.
void print_gate(const RunComparison& cmp, Gate gate) {
    std::vector<std::string> called, held;
    for (const auto& c : cmp.common) {
        if (c.verdict != Verdict::slower && c.verdict != Verdict::faster) continue;
        called.push_back(fmt::format("{} {}", c.id, to_string(c.verdict)));
        if (c.holds) held.push_back(fmt::format("{} {} (p {:.2g})", c.id, to_string(c.verdict), c.family_p));
    }
    const bool fails = gate_fails(cmp, gate);
    if (called.empty()) {
        fmt::print("gate: no case called faster or slower: exit 0\n");
    } else if (gate == Gate::case_by_case) {
        fmt::print("gate (case by case): {} of {} cases called faster or slower at 95%: exit {}\n", called.size(), cmp.common.size(),
                   fails ? 1 : 0);
    } else {
        fmt::print("gate: {} of {} cases called faster or slower at 95% each; over all {} (Holm), {}: exit {}\n", called.size(),
                   cmp.common.size(), cmp.common.size(), held.empty() ? "none holds" : fmt::format("{} hold: {}", held.size(), fmt::join(held, ", ")),
                   fails ? 1 : 0);
    }
}

void write_comparison_json(const std::string& path, const RunComparison& cmp, const std::string& before, const std::string& after) {
    nlohmann::json benchmarks = nlohmann::json::array();
    for (const auto& c : cmp.common)
        benchmarks.push_back({{"id", c.id}, {"before_ns", c.before_ns}, {"after_ns", c.after_ns}, {"basis", to_string(c.basis)},
                              {"reference", c.reference},
                              {"ratio", c.ratio.value}, {"ci_low", c.ratio.ci.low}, {"ci_high", c.ratio.ci.high},
                              {"p_value", c.test.p_value}, {"verdict", to_string(c.verdict)}, {"margin", c.margin}, {"family_p", c.family_p},
                              {"holds", c.holds}, {"caveat", c.caveat}});
    const nlohmann::json j = {{"before", results_folder(before).string()},
                              {"after", results_folder(after).string()},
                              {"benchmarks", benchmarks},
                              {"only_before", cmp.only_before},
                              {"only_after", cmp.only_after},
                              {"anchor", {{"before_ns", cmp.anchor_before_ns}, {"after_ns", cmp.anchor_after_ns}, {"match", cmp.anchors_match}}},
                              {"machine_event", cmp.machine_event},
                              {"machine_warning", cmp.machine_warning}};
    if (path == "-") {
        fmt::print("{}\n", j.dump(1));
        return;
    }
    write_atomically(path, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary);
        out << j.dump(1) << '\n';
        if (!out.flush()) throw InputError(fmt::format("{}: cannot write", path));
    });
}

}  // namespace

Command add_compare(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("compare", "compare two runs benchmark by benchmark; exit 1 when a case is SLOWER beyond chance over all the cases (see --gate)");
    struct Options {
        std::string before, after;
        CompareSettings settings;
        bool chart = false, allow_different = false;
        std::string json;
        std::string history = default_history_file;
    };
    auto o = std::make_shared<Options>();
    sub->add_option("BEFORE", o->before, "results folder or results.json")->required();
    sub->add_option("AFTER", o->after, "results folder or results.json")->required();
    sub->add_option("--floor", o->settings.effect_floor, "smallest relative change worth a verdict")->capture_default_str();
    sub->add_option("--machine-floor", o->settings.machine_floor,
                    "smallest relative change worth a verdict on the anchor or on absolute time, which carry the machine's own "
                    "movement between runs")
        ->capture_default_str();
    sub->add_option("--gate", o->settings.gate,
                    "what exit 1 means: family = a SLOWER case that holds over all the cases compared (Holm's correction, "
                    "so identical builds fail at most 5% of compares however many cases); case = any SLOWER case at 95% alone")
        ->transform(CLI::CheckedTransformer(std::map<std::string, Gate>{{"family", Gate::family}, {"case", Gate::case_by_case}}))
        ->default_str("family");
    sub->add_option("--json", o->json, "also write the verdicts as JSON to this file ('-': standard output), for CI gates");
    sub->add_flag("--allow-different", o->allow_different,
                  "compare runs whose size, scene files, device, driver or settings differ (refused otherwise), listing the differences");
    add_history_option(sub, o->history,
                       "whose between-run spreads replace --machine-floor where it holds 3 runs of a case, and whose machine spread "
                       "tells a machine event from a change (read only; absent: the fixed floor)");
    sub->add_flag("--chart", o->chart, "also draw the ratios with their CIs: AFTER/compare-vs-<BEFORE>.png and .svg");
    return {sub, [o, &common] {
                const RunResults before = read_results(o->before), after = read_results(o->after);
                check_comparable(run_differences(before, after), o->allow_different);
                CompareSettings settings = o->settings;
                if (!o->history.empty() && std::filesystem::exists(o->history))
                    settings.history = history_spreads(existing_history(o->history), before, after);
                const RunComparison cmp = compare_runs(before, after, settings);
                if (cmp.common.empty()) throw InputError("the two runs share no benchmark");
                Table table({"benchmark", "before ms", "after ms", "basis", "ratio", "95% CI", "U-test p", "verdict"});
                for (const auto& c : cmp.common) {
                    table.add({c.id, fmt::format("{:.3f}", c.before_ns * 1e-6), fmt::format("{:.3f}", c.after_ns * 1e-6), to_string(c.basis),
                               fmt::format("{:.3f}", c.ratio.value), fmt::format("[{:.3f}, {:.3f}]", c.ratio.ci.low, c.ratio.ci.high),
                               fmt::format("{:.3g}", c.test.p_value), verdict_text(c)});
                }
                table.print();
                print_machine_movement(cmp, settings.history);
                for (const auto& c : cmp.common)
                    if (!c.caveat.empty() && c.caveat != cmp.machine_event) fmt::print("{}: no verdict beyond {}: {}\n", c.id, to_string(c.verdict), c.caveat);
                print_only_in(o->before, cmp.only_before);
                print_only_in(o->after, cmp.only_after);
                if (!o->json.empty()) write_comparison_json(o->json, cmp, o->before, o->after);
                print_gate(cmp, o->settings.gate);
                const int verdict = gate_fails(cmp, o->settings.gate) ? 1 : 0;
                return o->chart ? std::max(verdict, chart_comparison(common, o->before, o->after, cmp)) : verdict;
            }};
}

}  // namespace litbench::cli
