#pragma once
// stress.json: every variant and case scored, the cases as they were run,
// and per variant its worst verdict and the case that gave it.
#include <filesystem>

#include <nlohmann/json.hpp>

#include "stress/stress_suite.hpp"

namespace litbench {

struct VariantStressSummary {
    std::string variant;
    StressVerdict worst = StressVerdict::skipped;
    std::string worst_case;  // the first case with the worst verdict
    int robust = 0, fragile = 0, broken = 0, skipped = 0;
};

std::vector<VariantStressSummary> summarise_by_variant(const StressReport& report);

// How bad a verdict is: skipped 0, robust 1, fragile 2, broken 3.
int severity(StressVerdict verdict);

// The variant, case and verdict of every score in a stress.json (the rest of
// each score is left at its default); InputError naming the file and key.
std::vector<StressScore> read_stress_scores(const std::filesystem::path& stress_json);

nlohmann::json to_json(const StressReport& report, const nlohmann::json& context);

// <folder>/stress.json, written atomically.
void write_stress_results(const std::filesystem::path& folder, const StressReport& report, const nlohmann::json& context);

}  // namespace litbench
