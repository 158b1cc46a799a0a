#include "results/findings.hpp"

#include <fmt/format.h>

namespace litbench {

std::string finding_line(const Finding& f) {
    std::string line = fmt::format("{} ({}): ", f.family, f.where);
    if (f.recommended.empty()) return line + "no member passes; " + f.passed_over;
    line += f.recommended;
    if (f.recommended != f.against) {
        line += fmt::format(" {:.3g} [{:.3g}, {:.3g}]", f.ratio, f.ratio_low, f.ratio_high);
        if (f.chosen_among > 1) line += fmt::format(" ({:.4g}% CI, corrected for choosing among {} members)", 100 * f.confidence, f.chosen_among);
        line += fmt::format(" vs {} {} (floor {:.3g}%)", f.against, f.verdict, 100 * f.floor);
    }
    if (f.across_runs > 0)
        line += fmt::format(", over {} runs {:.3g} [{:.3g}, {:.3g}]{}", f.across_runs, f.across_ratio, f.across_low, f.across_high,
                            f.in_machine_state ? " (this run's measured in that machine state)" : "");
    if (f.groups.size() > 1 && f.ratio_min != f.ratio_max) line += fmt::format(", {:.3g} to {:.3g} over {} groups", f.ratio_min, f.ratio_max, f.groups.size());
    if (f.scored) line += fmt::format("; ref p99 {:.3g}, max {:.3g}", f.ref_p99_abs, f.ref_max_abs);
    if (!f.stress.empty()) line += fmt::format("; stress {}{}", f.stress, f.stress_case.empty() ? "" : " (" + f.stress_case + ")");
    if (!f.passed_over.empty()) line += "; " + f.passed_over;
    return line;
}

}  // namespace litbench
