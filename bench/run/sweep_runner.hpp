#pragma once
// Runs a sweep: validate the clock once per device, then measure every group
// in paired rounds (group_sampler.hpp) over `visits` visits spread over the
// whole run, each visit a fresh shuffle of the groups (randomised multiple
// interleaved trials, Abedi and Brecht, ICPE 2017) with freshly allocated GL
// objects, the anchor workload sampled in every round. After a group's last
// visit: Google Benchmark times each member again, one frame is scored
// against the float64 reference, and the group goes to the caller (who
// writes it out at once, so an interrupted run keeps it).
#include <chrono>
#include <filesystem>
#include <functional>
#include <future>
#include <optional>
#include <random>
#include <regex>
#include <set>
#include <string>

#include "draw/render_case.hpp"
#include "image/image.hpp"
#include "measure/group_sampler.hpp"
#include "measure/statistics.hpp"
#include "measure/timer_mode.hpp"
#include "reference/reference_shading.hpp"
#include "results/result_cache.hpp"
#include "results/run_results.hpp"
#include "run/calibration_facts.hpp"
#include "run/cost_counters.hpp"
#include "spec/catalogue.hpp"
#include "sweep/sweep.hpp"

namespace litbench {

class CpuClock;
class ReferenceCache;

struct RunSettings {
    SamplingSettings sampling;
    double cpu_min_time_s = 0.05;  // Google Benchmark's loop per case
    bool reference = true;         // score each case against the float64 reference
    std::filesystem::path images;  // non-empty: each case's PNG, EXR and reference heatmap go here
    std::filesystem::path cache;   // non-empty: reuse measurements whose inputs are unchanged
    bool force = false;            // measure again even when the cache has the case
    bool shader_clock = false;     // also clock the lighting code in an instrumented build (shader_clock.hpp)
    // Set: groups whose baseline id matches also measure a byte-identical
    // copy of the baseline, the A/A self-test.
    std::optional<std::regex> aa_groups;
};

// Where the wall time went: the harness must spend it drawing measured frames.
struct RunAccounting {
    double total_s = 0, measured_s = 0, warmup_s = 0, compile_s = 0, reference_s = 0, timer_check_s = 0;
    double images_s = 0;  // waiting for image writes: the part that compiling did not hide
    CountingSeconds counting;  // after each case's measured batches: what explains its time
    double other_s() const {
        return total_s - measured_s - warmup_s - compile_s - reference_s - images_s - timer_check_s - counting.total();
    }
};

struct RunEvents {
    std::function<void(std::size_t done, std::size_t total, const std::string& current)> progress;
    std::function<void(const RunResults&)> group_finished;  // results so far, after each group
};

// The anchor as the results record it: what it is, and its time over the run.
struct AnchorSummary {
    std::string hash;  // of its GLSL, scene file and size: anchors compare only when equal
    double median_ns = 0;
    Interval ci;
};

struct GroupMember;

class SweepRunner {
public:
    SweepRunner(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, RunSettings settings);
    ~SweepRunner();

    // Cases whose id is in `results` already (resumed) are not measured again.
    void run(const Sweep& sweep, RunResults& results, const RunEvents& events);

    const TimerDecision& timer() const { return timer_; }
    const RunAccounting& accounting() const { return accounting_; }
    const CalibrationFacts& calibration() const { return facts_; }
    AnchorSummary anchor() const;

private:
    struct Group;
    struct Progress {
        std::size_t steps = 0, total_steps = 0;  // member visits
    };
    Group prepare_group(const std::string& group_id, const std::vector<const SweepCase*>& cases) const;
    bool reuse_cached(const Group& group, RunResults& results) const;
    void count_static_mixes(const std::vector<Group>& groups);
    void measure_in_passes(std::vector<Group>& groups, RunResults& results, const RunEvents& events, Progress progress,
                           std::chrono::steady_clock::time_point start);
    std::string cache_key_of(const PreparedCase& prepared, const std::string& id) const;
    std::optional<std::vector<CaseResult>> cached_group(const std::vector<std::string>& keys) const;
    void prepare_anchor(int width, int height);
    void decide_timer(int width, int height);
    void plan_group_measurement(Group& group);
    void keep_group_busy(Group& group);
    void record_visit_clocks(const Group& group, const GpuReading& before);
    double allocate(std::unique_ptr<CaseRenderer>& renderer, const PreparedCase& prepared, ProgramCache* programs,
                    CaseBuffers buffers = {});
    void visit(Group& group);
    std::vector<CaseResult> finish(Group& group);
    void add_cpu_clock(const Group& group, CaseResult& r, const CaseRenderer& renderer);
    void count_and_score(Group& group, std::vector<CaseResult>& out);
    struct CaseImages {
        std::string id;
        Image image;
        const ReferenceImage* reference = nullptr;  // set when scored
    };
    std::vector<CaseImages> score_images(const Group& group, std::vector<CaseResult>& out, std::vector<Image> frames);
    void start_writing(std::vector<CaseImages> cases);
    void wait_for_images();

    GlContext* context_;
    const Catalogue* catalogue_;
    const DataPaths* paths_;
    RunSettings settings_;
    TimerDecision timer_;
    bool timer_decided_ = false;
    WorkSettings work_;
    CalibrationFacts facts_;
    std::unique_ptr<GpuSensor> sensor_;  // a hardware device's clocks, where its driver reports them
    RunAccounting accounting_;
    std::optional<ResultCache> cache_;
    AnchorSpec anchor_spec_;
    std::unique_ptr<PreparedCase> anchor_;
    std::unique_ptr<CaseRenderer> pass_anchor_;  // this pass's over the groups
    std::string anchor_hash_;
    Clusters anchor_samples_;  // per group visit
    std::unique_ptr<ProgramCache> program_cache() const;  // a visit's: programs afresh, binaries from disk
    std::unique_ptr<ReferenceCache> references_;
    std::unique_ptr<CpuClock> cpu_clock_;
    std::unique_ptr<CostCounters> counters_;
    std::mt19937 layout_random_;  // allocation orders and padding
    std::future<void> images_in_flight_;
};

// Per group: mark the cases no other case beats on both time and reference error.
void mark_pareto_front(std::vector<CaseResult>& cases);

}  // namespace litbench
