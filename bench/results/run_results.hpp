#pragma once
// What a run produced, as litbench reads and writes it. On disk it is Google
// Benchmark's JSON schema (a `context` and `benchmarks[]`), so its own
// compare.py loads it: every sample is an "iteration" entry named by the case
// id, and one "aggregate" entry `<id>_median` carries litbench's fields.
#include <filesystem>
#include <cstdint>
#include <map>
#include <optional>
#include <limits>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/case_result.hpp"
#include "results/findings.hpp"
#include "results/run_analysis.hpp"
#include "results/run_context.hpp"

namespace litbench {

struct RunResults {
    RunContext context;  // host, GL, EGL device, size, litbench version, settings, timer decision
    std::vector<CaseResult> cases;
    std::vector<Finding> findings;  // recommend()'s answer; empty in files written before it
    // What the cases mean, computed once (analyse_run) when the run, merge or
    // chart is done; absent in a snapshot written while the run goes.
    std::optional<RunAnalysis> analysis;
};

// The layout of results.json, written into every file as "schema_version".
// Raised when a key changes meaning or goes; a file without it is version 1.
// 2: instruction_mix's uniform_loads no longer count SSBO loads, which
// storage_loads counts (a version 1 mix reads with storage_loads 0).
// 3: a case's ref_* and anchor_* keys are absent where it was not scored or
// had no anchor (before, zeros), and context.self_test moved to analysis.
inline constexpr int results_schema_version = 3;

nlohmann::json to_json(const RunResults& results);
// InputError naming the file and the entry for anything malformed, and for
// a file of a newer schema than this litbench reads.
RunResults from_json(const nlohmann::json& j, const std::string& source);
RunResults read_results(const std::filesystem::path& file_or_folder);

// results.json, samples.csv and summary.md, each written atomically.
void write_results(const std::filesystem::path& folder, const RunResults& results);
// results.json alone, which is all --resume reads: the snapshot a run keeps
// while measuring (samples.csv and summary.md tripled its cost, 4 s of the
// main job's run).
void write_results_json(const std::filesystem::path& folder, const RunResults& results);


}  // namespace litbench
