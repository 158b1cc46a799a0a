#pragma once
// Why a case costs what it does, as a linear model per variant and scene:
//   time = a + b * fragments + c * fragments * lights
// over the cases its axes produce (fragments: the fragment shader invocations
// counted; fragments * lights: light_fragments, each draw's fragments times
// the lights it loops over, so that where lights are culled per draw c is
// still the cost of one light shaded at one fragment). A term is fitted only where its regressor varies:
// on a light-count sweep the fragments are constant, so a absorbs b * fragments
// and c is the cost of one light at one fragment. Weighted least squares,
// coefficients with 95% t intervals; each case's residual, the case flagged
// where the model does not explain it; and each case predicted from a fit
// without it (held out), the model's test. Cases are weighted by their CIs.
// The model takes one code whose cost per light is fixed: where the light
// count is compiled in, each count is its own code and the held-out error
// measures how the driver's code changes with the count, not the model.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/case_result.hpp"
#include "results/weighted_least_squares.hpp"

namespace litbench {

enum class CostTermKind { fixed, per_fragment, per_fragment_light };
const char* to_string(CostTermKind kind);  // "ns", "ns/fragment", "ns/fragment/light"

struct CostTerm {
    CostTermKind kind;
    double value = 0, low = 0, high = 0;
    // The data pin the term down only when its interval excludes 0: one
    // holding 0 (a fixed cost of 6.9 ms [-43, 57] ms) says nothing of its size.
    bool determined() const { return low > 0 || high < 0; }
};

// What a fit's times are: each case's time on the anchor (its ratio to the
// anchor sampled in the same rounds, times the anchor's median over the run),
// which cancels the machine's drift between the groups a sweep spans; or,
// where a case has no anchor ratio (older results, a hand-made file), its
// measured time.
enum class CostBasis { anchor, time };
const char* to_string(CostBasis basis);

struct CaseFit {
    std::string id;
    double measured_ns = 0, predicted_ns = 0, held_out_ns = 0;  // on the fit's basis; held out: predicted by a fit without this case
    double residual = 0;                                           // (measured - predicted) / measured
    bool unexplained = false;  // the prediction is outside the case's 95% CI and more than unexplained_residual off
};

struct CostFit {
    std::string family, scene, variant;
    CostBasis basis = CostBasis::time;
    std::vector<CostTerm> terms;
    std::vector<CaseFit> cases;
    double held_out_max_error = 0;  // max |held_out - measured| / measured; 0 when too few cases to hold one out
    bool light_count_in_code = false;  // its light counts are several codes (CaseResult::light_count_in_code)
    // Per-draw light lists shade a share of the drawn lights that changes
    // with their count: c is per light shaded, and no line in the lights
    // drawn draws the fit (light_sweeps.hpp).
    LightCulling light_culling = LightCulling::none;
    // The terms' covariance (in their order: the residuals' scale times
    // (X'WX)^-1) and the t of their 95% intervals: what an interval of the
    // fit's time at some case needs, which the terms' own intervals do not
    // give, since the fixed cost and the slope are estimated together.
    Matrix covariance;
    double t_quantile = 0;
    const CostTerm* term(CostTermKind kind) const;
};

// The fit's time at these regressors with its 95% interval: x'beta ± t sqrt(x' cov x),
// the interval of the fitted time there, not of one more measurement of it.
struct FittedTime {
    double ns = 0, low = 0, high = 0;
};
FittedTime fitted_time(const CostFit& fit, double fragments, double light_fragments);

inline constexpr double unexplained_residual = 0.10;

// One fit per variant, scene, clock and draws per frame with more counted cases than terms; cases
// without fragment counts, and A/A copies, are left out. `anchor_ns`: the
// run's anchor median (anchor_median_ns), 0 to fit measured times.
std::vector<CostFit> fit_cost_models(const std::vector<CaseResult>& cases, double anchor_ns = 0);

// Variants on one scene whose fragment stage has the same static
// mix (the same math, and as many loads from the same kind of memory: a
// uniform array and a UBO both read constant buffers, an SSBO does not) and
// whose light counts are one code or a code each alike should cost the same
// per fragment and light: whether their c intervals overlap.
struct PerLightAgreement {
    std::string scene, a, b;
    bool agree = false;
};
std::vector<PerLightAgreement> same_code_agreement(const std::vector<CostFit>& fits, const std::vector<CaseResult>& cases);

// The shader clock validated as the timer query is: against the measured
// time on the same work. On each clocked light sweep, the clock's ticks per
// fragment rise by some ticks per light; divided by the fit's measured
// ns/fragment/light that is the clock's rate in ticks per ns, which must be
// the same on every sweep (within clock_agreement) for the clock to measure
// what the time measures.
struct ShaderClockCheck {
    int sweeps = 0;
    double ticks_per_ns_low = 0, ticks_per_ns_high = 0;  // over the sweeps
    bool trusted = false;
    std::string reason;
};
inline constexpr double clock_agreement = 0.15;  // high / low - 1 at most
ShaderClockCheck validate_shader_clock(const std::vector<CostFit>& fits, const std::vector<CaseResult>& cases);
nlohmann::json to_json(const ShaderClockCheck& check);

nlohmann::json to_json(const std::vector<CostFit>& fits);

// The report's "why": what differs between a case and its group's baseline
// in counted fragments and in the fragment stage's static instruction mix,
// e.g. "same fragments; +1 transcendental, +4 instructions". Empty for the
// baseline itself and where neither was counted.
// The clock's tick ratio joins it where `clock_trusted`.
std::string difference_from_baseline(const CaseResult& c, const CaseResult& baseline, bool clock_trusted);


}  // namespace litbench
