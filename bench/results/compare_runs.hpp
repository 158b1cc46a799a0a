#pragma once
// Two runs, benchmark by benchmark: the ratio of their clustered estimates
// with a t interval over visits (statistics.hpp), and a verdict that needs
// the interval to exclude 1 and an effect above the floor, or equivalence
// within it (nvbench's compare has no test; Google Benchmark's has no effect
// size). A Mann-Whitney U test is reported beside it but decides
// nothing: it takes the blocks of one visit as independent, which they are
// not, and the clustered interval is the test this design supports.
//
// Absolute times move between runs on a shared machine (7% to 55% here,
// every member of a group together), so a case is judged on the steadiest
// basis both runs support, in this order:
//   baseline  its ratio to its group's baseline, when the baseline's GLSL is
//             unchanged between the runs: paired rounds cancel the machine;
//   sibling   where the baseline's GLSL changed (or the case is the baseline):
//             its ratio to another member of its group whose GLSL both runs
//             share, paired the same way. Judged on the anchor instead, a
//             changed baseline's 5% slowdown was missed and an unchanged
//             sibling called FASTER, its anchor ratio moved 5% by the machine;
//   anchor    its time relative to the anchor workload measured in the same
//             rounds, when both runs have byte-identical anchors;
//   time      its absolute time (older results, or anchors that differ).
// Each series is summarised per visit (clustered_median_ratio).
#include <map>
#include <string>
#include <vector>

#include "measure/statistics.hpp"
#include "results/run_results.hpp"

namespace litbench {

enum class Verdict { same, faster, slower, unsure };
const char* to_string(Verdict verdict);

enum class Basis { baseline, sibling, anchor, time };
const char* to_string(Basis basis);

// What compare's exit status answers. Each verdict is a 95% call about its
// own case; a gate over m cases at 95% each would fail identical code on
// about 5% of m by chance alone (0.8% of 128 cases, one a compare, was
// measured on back-to-back runs of one build here). So by default the gate
// asks one question of the whole comparison, with Holm's step-down
// correction over the m cases (Holm, "A simple sequentially rejective
// multiple test procedure", 1979): it fails at most 5% of comparisons of
// identical builds, however many cases they hold.
enum class Gate { family, case_by_case };

// What earlier runs of the device say (history/run_history.hpp), where the
// history holds at least 3: per case id, the smallest relative change of its
// anchor-normalised and of its absolute time that two runs of one build do
// not reach 95% of the time, and how far apart two runs' anchor times may be
// before the machine itself changed.
struct HistorySpreads {
    std::map<std::string, double> anchor_floor, time_floor;
    double machine_threshold = 0;  // 0: no history of the machine
    std::size_t machine_runs = 0;
};

struct CompareSettings {
    Gate gate = Gate::family;
    double effect_floor = 0.02;  // changes under 2% are never FASTER or SLOWER
    // The same for verdicts on the anchor or on absolute time, which carry how
    // the machine moved between the runs, which no single run can measure:
    // on the 2-core build machine, baselines' anchor-normalised times moved up
    // to 10% between back-to-back runs of one build.
    double machine_floor = 0.10;
    // Where the history has a case's floor on the anchor or time basis, it
    // replaces machine_floor there.
    HistorySpreads history;
};

struct BenchmarkComparison {
    std::string id;
    double before_ns = 0, after_ns = 0;
    Ratio ratio;  // after / before, on `basis`
    RankTest test;
    Basis basis = Basis::time;
    std::string reference;  // on the sibling basis: the member judged against
    Verdict verdict = Verdict::unsure;
    // The floor the verdict used: FASTER and SLOWER are beyond it, SAME is
    // equivalent within it (the margin printed beside SAME).
    double margin = 0;
    // For a FASTER or SLOWER verdict: its p-value under the interval's t
    // model, and whether it holds for the comparison as a whole (Holm). 1 and
    // false for the other verdicts.
    double family_p = 1;
    bool holds = false;
    // Why no FASTER or SLOWER could be given whatever the numbers: the runs
    // batched the case differently (frames per sample), which moves
    // per-frame times on a driver that overlaps consecutive frames.
    std::string caveat;
};

struct RunComparison {
    std::vector<BenchmarkComparison> common;
    std::vector<std::string> only_before, only_after;
    // How far the machine itself moved: the anchor's median time in each run
    // (0 where a run has none), and whether the anchors are the same workload.
    double anchor_before_ns = 0, anchor_after_ns = 0;
    bool anchors_match = false;
    // Set where the two anchors are further apart than the history's machine
    // threshold, or where either run found its own machine state differing
    // from its history (its anchor, or its ratios outside their intervals over
    // runs): the machine changed between the runs, so no case gets a verdict.
    std::string machine_event;
    // Set where no history of the machine can say whether the anchors'
    // distance beyond the machine floor is a machine event: the verdicts
    // stand, since the machine drifts that far between identical runs here,
    // but one between unlike shaders may be the machine's.
    std::string machine_warning;
};

// A case's series on `basis`, split by visit (one cluster for older results
// without visits); not the sibling basis, which needs the member (compare_runs).
Clusters series(const CaseResult& c, Basis basis);

// What makes two runs' numbers incomparable: a different size, scene file,
// device, driver or harness setting. Keys only one run records (older
// results) and the ones that only select cases (filter, family, shard, axes,
// sets, aa) are not differences.
struct RunDifference {
    std::string what, before, after;
};
std::vector<RunDifference> run_differences(const RunResults& before, const RunResults& after);

RunComparison compare_runs(const RunResults& before, const RunResults& after, const CompareSettings& settings);
// Whether the comparison fails its gate: a SLOWER case that holds (family)
// or any SLOWER case (case_by_case).
bool gate_fails(const RunComparison& cmp, Gate gate);
// FASTER or SLOWER: the 95% interval excludes 1 and the change is over the
// floor. SAME: equivalent within the floor. UNSURE: neither.
Verdict judge(const Ratio& ratio, const CompareSettings& settings);
// The two one-sided tests of equivalence (Schuirmann, 1987): each at 5%, that
// the ratio is above 1 - margin and below 1 + margin; together, the 90%
// interval inside [1 - margin, 1 + margin]. Where SAME asked only for the
// estimate within the floor and the 95% interval within twice it, it was a
// test at 2.5% a side with twice the margin it printed.
inline constexpr double equivalence_alpha = 0.05;
bool equivalent(const Ratio& ratio, double margin);

}  // namespace litbench
