#include "results/findings.hpp"

#include <fmt/format.h>

#include "results/readable.hpp"

namespace litbench {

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
    if (!c.across_note.empty()) line += ", " + c.across_note;
    if (!c.groups_note.empty()) line += ", " + c.groups_note;
    if (!c.ref_p99.empty()) line += fmt::format("; ref p99 {}, max {}", c.ref_p99, c.ref_max);
    if (!c.stress.empty()) line += "; stress " + c.stress;
    if (!f.passed_over.empty()) line += "; " + f.passed_over;
    return line;
}

}  // namespace litbench
