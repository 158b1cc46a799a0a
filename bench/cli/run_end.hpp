#pragma once
// What `litbench run` prints at its end: the run's analysis as it is
// (results/run_analysis.hpp), so the terminal says what summary.md and
// report.html say.
#include <filesystem>

#include "results/run_results.hpp"
#include "run/sweep_runner.hpp"

namespace litbench::cli {

enum class EndDetail { findings_only, normal, verbose };

// The findings first; the tables and the time accounting only when asked for.
void print_run_end(const RunResults& results, EndDetail detail, const RunAccounting& accounting, const std::filesystem::path& out);

}  // namespace litbench::cli
