#pragma once
// Two runs, benchmark by benchmark: the ratio of medians with a bootstrap CI,
// a Mann-Whitney U test on the samples, and a verdict that needs both
// significance and an effect above the floor (nvbench's compare has no test;
// Google Benchmark's has no effect size).
#include <string>
#include <vector>

#include "measure/statistics.hpp"
#include "results/run_results.hpp"

namespace litbench {

enum class Verdict { same, faster, slower, unsure };
const char* to_string(Verdict verdict);

struct CompareSettings {
    double effect_floor = 0.02;  // changes under 2% are never FASTER or SLOWER
    double alpha = 0.05;
};

struct BenchmarkComparison {
    std::string id;
    double before_ns = 0, after_ns = 0;
    Ratio ratio;  // after / before
    RankTest test;
    Verdict verdict = Verdict::unsure;
};

struct RunComparison {
    std::vector<BenchmarkComparison> common;
    std::vector<std::string> only_before, only_after;
};

RunComparison compare_runs(const RunResults& before, const RunResults& after, const CompareSettings& settings);
Verdict judge(const Ratio& ratio, const RankTest& test, const CompareSettings& settings);

}  // namespace litbench
