#pragma once
// The answer a run gives, one row per family (more where the answer changes
// along an axis): which variant to use, how much faster it is than the
// family's baseline and whether that is real (compare's verdict and floor),
// how accurate it is, how it fares under stress, and why a faster variant
// was passed over. Computed by recommend(); kept in results.json as "findings"
// (run_results.cpp reads and writes them).
#include <string>
#include <vector>

namespace litbench {

struct Finding {
    std::string family;
    std::vector<std::string> groups;  // the groups this row answers, sorted by scene, then axis values as numbers
    std::string where;                // those groups in words: "lightfield, lights=8, 32, 64"
    std::string against;              // the variant the ratio is to: the group's baseline, or run/chart --baseline
    std::string recommended;          // variant id; empty when no member passes
    std::string why;                  // why this one
    // Of the row's group where the recommended variant's claim is weakest (its largest ratio).
    std::string shown_group;
    double ratio = 1, ratio_low = 1, ratio_high = 1;
    // The confidence of that interval and of the group's verdicts: 1 - 0.05/m
    // where the recommendation chose among m members compared with `against`
    // (recommend.hpp says why); 0.95 where m is 1, or 0 (the baseline alone).
    double confidence = 0.95;
    int chosen_among = 1;  // m
    double ratio_min = 1, ratio_max = 1;  // over the row's groups
    std::string verdict;                  // FASTER, SAME, SLOWER, UNSURE or "-" for the variant against itself
    double floor = 0;                     // compare's effect floor the verdict used
    bool scored = false;                  // the run compared images against the float64 reference
    double ref_p99_abs = 0, ref_max_abs = 0;  // the worst over the row's groups
    std::string stress;       // worst stress verdict, "" when the folder has no stress.json
    std::string stress_case;  // the case that gave it
    std::string passed_over;  // one line on the fastest faster variant not recommended, if any
    // The shown ratio over earlier runs in the history (CaseResult::across),
    // where it has 3 or more; the verdict used it where it is the wider interval.
    int across_runs = 0;
    double across_ratio = 1, across_low = 1, across_high = 1;
    bool in_machine_state = false;  // this run's ratio is outside it, measured in a machine state the history does not share
    bool operator==(const Finding&) const = default;
};

// A finding's numbers and notes as text, written once here: the terminal's
// and summary.md's line and report.html's row are made of these. Empty where
// the finding has no such part (the baseline recommended has no ratio).
struct FindingCells {
    std::string ratio;        // "0.356 [0.350, 0.364]"
    std::string ci_note;      // "98.33% CI, corrected for choosing among 3 members"
    std::string verdict;      // "FASTER (floor 2%)"
    std::string across_note;  // "over 4 runs 0.95 [0.92, 0.975] (this run's measured in that machine state)"
    std::string groups_note;  // "0.9 to 0.95 over 3 groups"
    std::string ref_p99, ref_max, stress;
};
FindingCells finding_cells(const Finding& f);

// "multilight (lightfield, lights=8, 32, 64): ssbo-culled 0.356 [0.350, 0.364] (98.33% CI, corrected for
// choosing among 3 members) vs ssbo-attenuated FASTER ..." for the terminal and summary.md.
std::string finding_line(const Finding& f);

}  // namespace litbench
