#pragma once
// The counting phase after a case's measured batches, never inside them:
// what explains its time. Pipeline statistics (measure/pipeline_statistics.hpp), the
// static instruction mix of its variant (draw/variant_mix.hpp: the same as
// `list --json` shows, once per variant) and, when asked, the shader clock of
// an instrumented build (draw/shader_clock.hpp).
#include <map>
#include <vector>

#include "measure/pipeline_statistics.hpp"
#include "program/instruction_mix.hpp"
#include "reference/gbuffer.hpp"
#include "results/run_results.hpp"

namespace litbench {

// The counting phase of a measured case, its frame left in the target: its
// counts, the G-buffer's coverage and what they make of its measured time
// (median_ns, per scene draw). Leaves `result` as it is where the driver
// cannot count.
void record_pipeline_counts(GlContext& context, CaseRenderer& renderer, const GBuffer& coverage, CaseResult& result);
// From the counts and median_ns: ns per fragment invocation, per fragment
// and light shaded (light_fragments), and overdraw; 0 for each whose divisor is 0.
void derive_invocation_costs(CaseResult& result);

// Where the counting phase's wall time went.
struct CountingSeconds {
    double pipeline_s = 0, static_mix_s = 0, clock_s = 0;
    double total() const { return pipeline_s + static_mix_s + clock_s; }
};

class CostCounters {
public:
    CostCounters(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, bool shader_clock);
    // The static mixes of `variants`, counted before anything is measured.
    void count_mixes(const std::vector<const VariantSpec*>& variants, CountingSeconds& seconds);
    // Fills `result`'s counts; its median_ns must be final (the derived costs
    // divide it). Draws one frame, left in the renderer's target.
    void count(CaseRenderer& renderer, const GBuffer& coverage, CaseResult& result, CountingSeconds& seconds);

private:
    GlContext* context_;
    const Catalogue* catalogue_;
    const DataPaths* paths_;
    bool shader_clock_;
    struct VariantCode {
        ProgramMix mix;
        bool light_count_in_code = false;
    };
    VariantCode variant_code(const VariantSpec& variant);

    InstructionMixes mixes_;
    std::map<std::string, VariantCode> variant_mixes_;  // by variant id
};

}  // namespace litbench
