#pragma once
// Steps in a series over runs: where a case's level moved and stayed moved.
//
// Binary segmentation with a regression t test (docs/history.md): for every
// split of a segment into two parts of at least min_segment runs, the log
// values are fitted as level + step after the split + beta * the run's
// machine deviation (log of its anchor time over the series' median), and the
// split with the largest |t| of the step is kept when its p-value, times the
// number of splits tried (Bonferroni), is under alpha; then each side is
// searched again. E-Divisive means (Matteson and James, 2014), which MongoDB
// and Otava use, ranks splits the same way with a distribution-free
// statistic, but its permutation test cannot reach 5% below about 8 runs
// (6 runs have 20 distinct halves) and it has no place for the machine's
// state; the history starts at 3 runs and the machine moves cases by
// different amounts (issue 27), which the beta term absorbs.
#include <cstddef>
#include <span>
#include <vector>

namespace litbench {

struct ChangePoint {
    std::size_t index = 0;  // the first run of the new level
    double size = 0;        // the new level over the old, minus 1
    double confidence = 0;  // 1 - the corrected p-value
};

struct ChangeSettings {
    double alpha = 0.05;
    std::size_t min_segment = 2;
};

// `log_values` in run order; `log_machine` the same length, or empty for a
// series that is itself the machine (the anchor). Sorted by index.
std::vector<ChangePoint> find_change_points(std::span<const double> log_values, std::span<const double> log_machine,
                                            const ChangeSettings& settings = {});

}  // namespace litbench
