#pragma once
// The answer a run gives, one row per family (more where the answer changes
// along an axis): which variant to use, how much faster it is than the
// family's baseline and whether that is real (compare's verdict and floor),
// how accurate it is, how it fares under stress, and why a faster variant
// was passed over. Computed by recommend(); kept in results.json as "findings"
// (run_results.cpp reads and writes them).
#include <string>
#include <vector>

#include "results/run_context.hpp"

#include <nlohmann/json.hpp>

#include "measure/statistics.hpp"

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

    // Where `against` is the answer: the allowed members it costs the same as
    // (SAME: each one's equivalence interval inside the floor, at 1 - 0.10/m,
    // the two one-sided tests corrected as the pick is), and the widest of
    // those intervals, the one the claim rests on.
    std::vector<std::string> same_as;
    std::string same_widest;
    double same_ratio = 1, same_low = 1, same_high = 1, same_confidence = 0.9;
    // The allowed members that are not SAME, in the row's first group that has
    // any: "multilight/ssbo UNSURE 0.99 [0.96, 1.02]", the interval its verdict used.
    std::string differing;

    // FASTER or SLOWER by less than twice the floor: a rerun may change it.
    bool near_floor = false;

    // What would settle an UNSURE row: the visits at which its least settled
    // member's interval would decide against the floor with the spread it
    // measured (0: none found up to the cap; settle says why), the measuring
    // that costs, and the command that runs it.
    int settle_visits = 0;
    double settle_s = 0;
    std::string settle_member, settle, settle_command;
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
    std::string same;         // "SAME within ±2%: these 3 ways cost the same here (...); widest ..."
    std::string differing;    // the allowed members that are not SAME, where `against` is the answer
    std::string near_floor;   // "near the 2% floor: a rerun may change it"
    std::string settle;       // what would settle an UNSURE row (its command is Finding::settle_command)
    std::string ref_p99, ref_max, stress;
};
FindingCells finding_cells(const Finding& f);

// "multilight (lightfield, lights=8, 32, 64): ssbo-culled 0.356 [0.350, 0.364] (98.33% CI, corrected for
// choosing among 3 members) vs ssbo-attenuated FASTER ..." for the terminal and summary.md.
std::string finding_line(const Finding& f);

// The most visits a settle estimate looks at: run --visits's own limit.
inline constexpr int max_settle_visits = 100;

// The visits K' at which a ratio measured over `visits` visits would be
// decided against `floor`, its visits' spread staying what it measured
// (log_se x sqrt(visits)) and its estimate where it is: beyond the floor, its
// interval at `decide_confidence` excluding 1 (FASTER or SLOWER); within it,
// its interval at `same_confidence` inside the floor (SAME). 0 where no K' up
// to max_settle_visits would.
int visits_to_settle(const Ratio& ratio, int visits, double floor, double decide_confidence, double same_confidence);

// The `litbench run` that measures these variants at these places (case ids
// variant@place) again at `visits` visits, with the settings of `context`
// (a results.json context) that shape a measurement, its data folder, and
// `baseline` (run --baseline; empty: the group's) for the findings.
std::string rerun_command(const std::vector<std::string>& variants, const std::vector<std::string>& places, int visits,
                          const RunContext& context, const std::string& baseline);

}  // namespace litbench
