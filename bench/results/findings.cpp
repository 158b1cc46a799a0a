#include "results/findings.hpp"

#include <cmath>
#include <cstring>
#include <utility>

#include <fmt/format.h>

#include "results/readable.hpp"

namespace litbench {
namespace {

// "SAME within ±2%: these 3 ways cost the same here (a, b, c); widest b 0.992 [0.981, 1.004] (96.67% CI of the equivalence test, for 3 members)"
std::string same_text(const Finding& f) {
    std::string text = fmt::format("SAME within ±{:.3g}%: these {} ways cost the same here ({}, {}); widest {} {:.3g} [{:.3g}, {:.3g}] ({:.4g}% CI "
                                   "of the equivalence test",
                                   100 * f.floor, f.same_as.size() + 1, f.against, fmt::join(f.same_as, ", "), f.same_widest, f.same_ratio,
                                   f.same_low, f.same_high, 100 * f.same_confidence);
    return text + (f.chosen_among > 1 ? fmt::format(", corrected for {} members)", f.chosen_among) : ")");
}

std::string shell_quoted(const std::string& text) {
    std::string out = "'";
    for (const char c : text) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

std::string regex_alternatives(const std::vector<std::string>& literals) {
    std::vector<std::string> escaped;
    for (const std::string& literal : literals) {
        std::string e;
        for (const char c : literal) {
            if (std::strchr("\\^$.|?*+()[]{}", c)) e += '\\';
            e += c;
        }
        escaped.push_back(e);
    }
    return fmt::format("({})", fmt::join(escaped, "|"));
}

// litbench's own options that say where the run's data and device came from.
std::string sources_of(const RunSettingsRecord& s) {
    std::string options;
    if (!s.data.empty()) options += fmt::format(" --data {}", shell_quoted(s.data));
    for (const std::string& folder : s.variant_folders) options += fmt::format(" --variants {}", shell_quoted(folder));
    if (!s.device.empty()) options += fmt::format(" --device {}", shell_quoted(s.device));
    return options;
}

}  // namespace

FindingCells finding_cells(const Finding& f) {
    FindingCells c;
    if (f.recommended.empty()) return c;
    if (f.recommended != f.against) {
        c.ratio = fmt::format("{:.3g} [{:.3g}, {:.3g}]", f.ratio, f.ratio_low, f.ratio_high);
        if (f.chosen_among > 1) c.ci_note = fmt::format("{:.4g}% CI, corrected for choosing among {} members", 100 * f.confidence, f.chosen_among);
        c.verdict = fmt::format("{} (floor {:.3g}%)", f.verdict, 100 * f.floor);
    }
    if (f.across_runs > 0)
        c.across_note = fmt::format("over {} runs {:.3g} [{:.3g}, {:.3g}]{}", f.across_runs, f.across_ratio, f.across_low, f.across_high,
                                    f.in_machine_state ? " (this run's measured in that machine state)" : "");
    if (f.groups.size() > 1 && f.ratio_min != f.ratio_max)
        c.groups_note = fmt::format("{:.3g} to {:.3g} over {} groups", f.ratio_min, f.ratio_max, f.groups.size());
    if (f.recommended == f.against && !f.same_as.empty()) c.same = same_text(f);
    // Where `against` is the answer and nothing is SAME, the family's answer is still its verdict (UNSURE).
    if (f.recommended == f.against && c.same.empty() && !f.verdict.empty() && f.verdict != "-")
        c.verdict = fmt::format("{} (floor {:.3g}%)", f.verdict, 100 * f.floor);
    c.differing = f.differing;
    if (f.near_floor) c.near_floor = fmt::format("near the {:.3g}% floor: a rerun may change it", 100 * f.floor);
    c.settle = f.settle;
    if (f.scored) c.ref_p99 = readable(f.ref_p99_abs), c.ref_max = readable(f.ref_max_abs);
    if (!f.stress.empty()) c.stress = f.stress + (f.stress_case.empty() ? "" : " (" + f.stress_case + ")");
    return c;
}

std::string finding_line(const Finding& f) {
    std::string line = fmt::format("{} ({}): ", f.family, f.where);
    if (f.recommended.empty()) return line + "no member passes; " + f.passed_over;
    const FindingCells c = finding_cells(f);
    line += f.recommended;
    if (!c.ratio.empty())
        line += fmt::format(" {}{} vs {} {}", c.ratio, c.ci_note.empty() ? "" : " (" + c.ci_note + ")", f.against, c.verdict);
    if (c.ratio.empty() && !c.verdict.empty()) line += " " + c.verdict;
    if (!c.same.empty()) line += " " + c.same;
    if (!c.differing.empty()) line += " (" + c.differing + ")";
    if (!c.near_floor.empty()) line += " (" + c.near_floor + ")";
    if (!c.across_note.empty()) line += ", " + c.across_note;
    if (!c.groups_note.empty()) line += ", " + c.groups_note;
    if (!c.ref_p99.empty()) line += fmt::format("; ref p99 {}, max {}", c.ref_p99, c.ref_max);
    if (!c.stress.empty()) line += "; stress " + c.stress;
    if (!f.passed_over.empty()) line += "; " + f.passed_over;
    if (!c.settle.empty()) line += "; to settle: " + c.settle + (f.settle_command.empty() ? "" : ": " + f.settle_command);
    return line;
}

int visits_to_settle(const Ratio& ratio, int visits, double floor, double decide_confidence, double same_confidence) {
    if (visits < 2 || !std::isfinite(ratio.log_se) || !(ratio.value > 0)) return 0;
    const double d = std::log(ratio.value);
    // Beyond the floor the interval must exclude 1; within it, fit inside the floor.
    const bool beyond = std::abs(ratio.value - 1) > floor;
    const double half_width = beyond ? std::abs(d) : std::min(std::log1p(floor) - d, d - std::log1p(-floor));
    if (half_width <= 0) return 0;
    const double visit_sd = ratio.log_se * std::sqrt(static_cast<double>(visits));
    return visits_for_half_width(visit_sd, half_width, beyond ? decide_confidence : same_confidence, visits + 1, max_settle_visits);
}

std::string rerun_command(const std::vector<std::string>& variants, const std::vector<std::string>& places, int visits,
                          const RunContext& context, const std::string& baseline) {
    std::string command = fmt::format("litbench{} run --filter {} --visits {} --force", context.settings ? sources_of(*context.settings) : "",
                                      shell_quoted(fmt::format("^{}@{}$", regex_alternatives(variants), regex_alternatives(places))), visits);
    if (!baseline.empty()) command += fmt::format(" --baseline {}", shell_quoted(baseline));
    if (!context.size.empty()) command += " --size " + shell_quoted(context.size);
    if (!context.settings) return command;  // a snapshot or a run built in memory has no settings
    const RunSettingsRecord& s = *context.settings;
    command += fmt::format(" --max-noise {} --timeout {} --min-samples {} --sample-ms {} --cpu-min-time {} --seed {}", s.max_noise, s.timeout_s,
                           s.min_samples, s.sample_ms, s.cpu_min_time_s, s.seed);
    for (const std::string& axis : s.axes) command += " --axis " + shell_quoted(axis);
    for (const std::string& set : s.sets) command += " --set " + shell_quoted(set);
    if (!s.reference) command += " --no-reference";
    return command;
}

}  // namespace litbench
