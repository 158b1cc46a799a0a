#pragma once
// Runs a sweep group by group: compile, warm up, sample the group
// interleaved on the validated clock, time each member again with Google
// Benchmark, score one frame against the float64 reference, and hand each
// finished group to the caller (who writes it out at once, so an
// interrupted run keeps it).
#include <filesystem>
#include <functional>
#include <optional>
#include <set>
#include <string>

#include "measure/group_sampler.hpp"
#include "measure/timer_mode.hpp"
#include "results/result_cache.hpp"
#include "results/run_results.hpp"
#include "spec/catalogue.hpp"
#include "draw/render_case.hpp"
#include "sweep/sweep.hpp"

namespace litbench {

struct RunSettings {
    SamplingSettings sampling;
    double cpu_min_time_s = 0.05;  // Google Benchmark's loop per case
    bool reference = true;         // score each case against the float64 reference
    std::filesystem::path images;  // non-empty: each case's PNG, EXR and reference heatmap go here
    std::filesystem::path cache;   // non-empty: reuse measurements whose inputs are unchanged
    bool force = false;            // measure again even when the cache has the case
};

// Where the wall time went: the harness must spend it drawing measured frames.
struct RunAccounting {
    double total_s = 0, measured_s = 0, warmup_s = 0, compile_s = 0, reference_s = 0, timer_check_s = 0;
    double other_s() const { return total_s - measured_s - warmup_s - compile_s - reference_s - timer_check_s; }
};

struct RunEvents {
    std::function<void(std::size_t done, std::size_t total, const std::string& current)> progress;
    std::function<void(const RunResults&)> group_finished;  // results so far, after each group
};

class SweepRunner {
public:
    SweepRunner(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, RunSettings settings);

    // Cases whose id is in `results` already (resumed) are not measured again.
    void run(const Sweep& sweep, RunResults& results, const RunEvents& events);

    const TimerDecision& timer() const { return timer_; }
    const RunAccounting& accounting() const { return accounting_; }

private:
    std::string cache_key_of(const PreparedCase& prepared, const std::string& id) const;
    std::optional<std::vector<CaseResult>> cached_group(const std::vector<std::string>& keys) const;

    GlContext* context_;
    const Catalogue* catalogue_;
    const DataPaths* paths_;
    RunSettings settings_;
    TimerDecision timer_;
    bool timer_decided_ = false;
    RunAccounting accounting_;
    std::optional<ResultCache> cache_;
};

// Per group: mark the cases no other case beats on both time and reference error.
void mark_pareto_front(std::vector<CaseResult>& cases);

}  // namespace litbench
