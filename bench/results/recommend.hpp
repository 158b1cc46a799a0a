#pragma once
// The recommended variant of each family, from one run: the fastest member of
// each group whose image the family's declared relations allow (a chain of
// `identical` or `approximates` relations to the group's baseline, the
// measured reference error within the baseline's plus the chain's max_abs
// tolerance, and no `must_differ` with the baseline) and which no stress case
// found worse than the baseline (fragile or broken where the baseline is not). Faster means compare's FASTER on the paired ratio
// to the baseline, with compare's effect floor; without a FASTER member the
// baseline itself is the answer.
//
// Picking the fastest of several FASTER members favours whichever one's
// estimate came out lowest by chance, so its own 95% interval would cover
// its true ratio less often than 95%. In a group of m members compared
// (all but the one compared against) each is judged and shown on its
// interval at 1 - 0.05/m (Bonferroni): all m hold at once at least 95% of
// the time, so the picked one's does whichever is picked. With m = 1 that is
// the plain 95% interval.
#include <cstddef>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "results/compare_runs.hpp"
#include "results/findings.hpp"
#include "results/run_results.hpp"
#include "spec/variant_spec.hpp"
#include "stress/stress_score.hpp"

namespace litbench {

struct RecommendInputs {
    const std::vector<VariantSpec>* variants = nullptr;      // the catalogue: relations and tolerances
    // `litbench stress`'s scores (read_stress_scores); null: no stress results.
    // A member is passed over when a case finds it worse than the group's baseline.
    const std::vector<StressScore>* stress = nullptr;
    // Per family, the member that ratios, relations and stress are taken
    // against instead of the group's baseline (run/chart --baseline): "culled
    // against not culled", where the culled variant is declared identical to
    // the unculled one but not to the baseline.
    std::map<std::string, std::string> baselines;
    CompareSettings settings;  // the floor of the verdicts (baseline basis: effect_floor)

    // The family's entry in `baselines`; empty where none was asked for.
    std::string baseline_for(const std::string& family) const;
};

std::vector<Finding> recommend(const RunResults& results, const RecommendInputs& inputs);

// recommend() with the scores of the stress.json in `folder`, when it has one
// (the main job runs `litbench stress --out` into the run's folder first).
std::vector<Finding> recommend_in_folder(const std::filesystem::path& folder, const RunResults& results, RecommendInputs inputs);

// `a`'s time over `b`'s, two members of one group, from their paired blocks
// (each block's ratio to the group's baseline, so a block's a/b cancels the
// same rounds' machine state), its interval over visits as compare's, at
// `confidence`. Results without paired blocks have no interval
// but the run's own 95% one to the baseline: at another confidence, none.
Ratio member_ratio(const CaseResult& a, const CaseResult& b, double confidence = 0.95);

// The confidence each of `compared` members is judged at so that all their
// intervals hold at once 95% of the time: 1 - 0.05 / compared (Bonferroni).
double simultaneous_confidence(std::size_t compared);
// The same for SAME, the two one-sided tests of equivalence (compare_runs.hpp)
// at 5%/compared a side: the interval at 1 - 0.10 / compared inside the floor.
double equivalence_confidence(std::size_t compared);

}  // namespace litbench
