#pragma once
// What a run's cases mean, computed once from them (analyse_run) when a run,
// a merge or `chart` is done, and written into results.json: the cost models
// and light-count lines, the shader clock's verdict, each case's difference
// from its baseline, the A/A self-test, the warnings, and every sentence that
// explains them. The terminal, summary.md and report.html render it and
// compute nothing, so they say the same thing in the same words.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/cost_model.hpp"
#include "results/findings.hpp"
#include "results/frame_times.hpp"
#include "results/light_sweeps.hpp"

namespace litbench {

struct RunResults;

// The A/A self-test: how many byte-identical copies (run --aa) came out with a
// ratio CI that excludes 1, and the worst |ratio - 1| among them.
struct SelfTest {
    std::size_t pairs = 0, called_different = 0;
    double worst = 0;
};
SelfTest self_test(const std::vector<CaseResult>& cases);

// One fit's row of the cost-model table.
struct CostRow {
    std::string variant, scene, terms, held_out, unexplained;
};
CostRow cost_row(const CostFit& fit);

struct RunAnalysis {
    std::vector<CostFit> cost_models;
    std::vector<LightSweep> light_sweeps;
    std::optional<ShaderClockCheck> shader_clock;  // where the run clocked shaders or has a sweep to validate them on
    std::map<std::string, std::string> why;        // case id -> what differs from its baseline (cost_model.hpp)
    std::map<std::string, SampleTimePercentiles> sample_times;  // case id -> its p50, p90, p99 (frame_times.hpp)
    SelfTest self_test;
    std::vector<FindingCells> findings;  // one per RunResults::findings, in its order
    std::string findings_legend, self_test_line;
    std::string machine_state_line;  // the history's verdict; "" without one
    bool machine_state_differs = false;
    std::vector<std::string> warnings;  // what a reader must know before trusting the numbers
    std::string clock_line;              // the clock that measured, and why
    std::string cost_model_title, cost_model_legend;
    std::vector<CostRow> cost_rows;
    std::vector<std::string> cost_model_notes;
};

RunAnalysis analyse_run(const RunResults& results);

// The analysis's sentences and cells, as results.json's "analysis"; its fits
// and lines go to "cost_model", "light_sweeps" and "shader_clock".
nlohmann::json sentences_json(const RunAnalysis& analysis);

}  // namespace litbench
