#include "results/summary_markdown.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "results/sweep_order.hpp"

namespace litbench {
namespace {

// A zero derived figure had a zero divisor (no lights, nothing covered).
std::string counted(double value, const char* format) { return value > 0 ? fmt::format(fmt::runtime(format), value) : "-"; }

std::string counts_cells(const CaseResult& c) {
    if (!c.counts) return "- | - | -";
    return fmt::format("{} | {} | {}", counted(c.counts->ns_per_fragment, "{:.3g}"), counted(c.counts->ns_per_fragment_light, "{:.3g}"),
                       counted(c.counts->overdraw, "{:.3f}"));
}

// Its samples' p50 / p90 / p99 (frame_times.hpp), where the analysis has them.
std::string tail_cell(const CaseResult& c, const RunAnalysis* a) {
    if (!a) return "-";
    const auto times = a->sample_times.find(c.id);
    return times == a->sample_times.end() ? "-" : percentiles_ms_text(times->second);
}

std::string group_row(const CaseResult& c, const RunAnalysis* a) {
    const double half = (c.ci_high_ns - c.ci_low_ns) / 2;
    const std::optional<ReferenceScore>& scored = c.reference;
    const std::string anchor = c.anchor ? fmt::format("{:.3f}", c.anchor->ratio) : "-";
    return fmt::format("| {}{} | {:.3f} | {:.1f}% | {} | {:.3f} [{:.3f}, {:.3f}] | {} | {} | {} | {}{} | {} | {} | {} | {} |\n", c.variant,
                       c.aa_copy ? " (A/A copy)" : "", c.median_ns * 1e-6, 100 * half / c.median_ns, tail_cell(c, a), c.ratio, c.ratio_low, c.ratio_high,
                       anchor, c.samples_ns.size(), c.visits, to_string(c.stop_reason), c.reused ? " (reused)" : "",
                       scored ? fmt::format("{:.2e}", scored->max_abs) : "-", scored ? fmt::format("{:.2e}", scored->p99_abs) : "-",
                       c.pareto ? "*" : "", counts_cells(c));
}

// One group's table: its members in their stored order (the baseline first).
std::string group_table(const std::vector<const CaseResult*>& group, const RunAnalysis* a) {
    const CaseResult& first = *group.front();
    std::string md = fmt::format("\n### {}\n\n| variant | ms/frame | ±95% | p50 / p90 / p99 ms | vs {} | vs anchor | samples | visits | stop | ref max | ref p99 | front "
                                 "| ns/frag | ns/frag/light | overdraw |\n"
                                 "|---|---:|---:|---:|---:|---:|---:|---:|---|---:|---:|:-:|---:|---:|---:|\n",
                                 first.group, first.baseline.substr(0, first.baseline.find('@')));
    for (const CaseResult* member : group) md += group_row(*member, a);
    return md;
}

std::string cost_model(const RunAnalysis& a) {
    if (a.cost_rows.empty()) return {};
    std::string md = fmt::format("\n### {}\n\n{}\n\n| variant | scene | terms (95% CI) | held-out max error | unexplained cases |\n"
                                 "|---|---|---|---:|---|\n",
                                 a.cost_model_title, a.cost_model_legend);
    for (const CostRow& r : a.cost_rows) md += fmt::format("| {} | {} | {} | {} | {} |\n", r.variant, r.scene, r.terms, r.held_out, r.unexplained);
    for (const std::string& note : a.cost_model_notes) md += "\n" + note + "\n";
    return md;
}

// What follows the findings, one sentence a line, in the terminal and in summary.md alike.
std::vector<std::string> analysis_lines(const RunResults& results, const RunAnalysis& a) {
    std::vector<std::string> lines = {"legend: " + a.findings_legend};
    for (const std::string& w : a.warnings) lines.push_back("warning: " + w);
    if (!a.clock_line.empty()) lines.push_back(a.clock_line);
    if (!a.machine_state_line.empty()) lines.push_back((a.machine_state_differs ? "warning: " : "") + a.machine_state_line);
    const auto reused = std::ranges::count_if(results.cases, [](const CaseResult& c) { return c.reused; });
    if (reused > 0)
        lines.push_back(fmt::format("{} of {} reused (unchanged inputs, from the results cache or --resume; --force measures them again)",
                                    reused, results.cases.size()));
    lines.push_back(a.self_test_line);
    return lines;
}

}  // namespace

std::string run_end_text(const RunResults& results) {
    std::string text = "Findings, one line per family (the report has the details; `--verbose` prints every group's table):\n";
    for (const Finding& f : results.findings) text += finding_line(f) + "\n";
    if (results.analysis)
        for (const std::string& line : analysis_lines(results, *results.analysis)) text += line + "\n";
    return text;
}

std::string group_tables_markdown(const RunResults& results) {
    std::string md;
    const RunAnalysis* a = results.analysis ? &*results.analysis : nullptr;
    for (const std::vector<const CaseResult*>& group : groups_in_sweep_order(results.cases)) md += group_table(group, a);
    return md;
}

std::string summary_markdown(const RunResults& results) {
    if (!results.analysis) return group_tables_markdown(results);
    std::string md = "\n### Findings\n\n";
    for (const Finding& f : results.findings) md += "- " + finding_line(f) + "\n";
    for (const std::string& line : analysis_lines(results, *results.analysis)) md += "\n" + line + "\n";
    return md + group_tables_markdown(results) + cost_model(*results.analysis);
}

}  // namespace litbench
