#include "results/cost_model.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <optional>
#include <tuple>

#include <fmt/core.h>
#include <fmt/ranges.h>

#include "measure/student_t.hpp"
#include "results/weighted_least_squares.hpp"

namespace litbench {
namespace {

double regressor(CostTermKind kind, double fragments, double light_fragments) {
    switch (kind) {
        case CostTermKind::fixed: return 1;
        case CostTermKind::per_fragment: return fragments;
        case CostTermKind::per_fragment_light: return light_fragments;
    }
    return 0;
}

// Of a counted case: only those are fitted (fit_cost_models).
double regressor(CostTermKind kind, const CaseResult& c) {
    return regressor(kind, static_cast<double>(c.counts->fragment_invocations), static_cast<double>(c.counts->light_fragments));
}

// The terms whose regressor varies over the cases: a constant one is the intercept's.
std::vector<CostTermKind> terms_for(const std::vector<const CaseResult*>& cases) {
    std::vector<CostTermKind> terms{CostTermKind::fixed};
    const auto varies = [&](auto value) {
        return std::ranges::any_of(cases, [&](const CaseResult* c) { return value(*c) != value(*cases.front()); });
    };
    if (varies([](const CaseResult& c) { return c.counts->fragment_invocations; })) terms.push_back(CostTermKind::per_fragment);
    if (varies([](const CaseResult& c) { return c.lights; })) terms.push_back(CostTermKind::per_fragment_light);
    return terms;
}

// A case's time as the fit takes it, with its 95% interval.
struct Observation {
    const CaseResult* c;
    double ns, low, high;
};

// Where the run sampled its anchor in every round, each case's time over the
// anchor's in the same rounds, times the anchor's median over the run: a
// light sweep's counts are different groups measured minutes apart, and the
// machine's drift between them moves a case and the anchor alike, so it
// cancels in their ratio. Its interval is the anchor ratio's, or the time's
// relative one where the ratio has none.
std::optional<Observation> on_anchor(const CaseResult& c, double anchor_ns) {
    if (anchor_ns <= 0 || !c.anchor || c.anchor->ratio <= 0) return std::nullopt;
    const AnchorRatio& a = *c.anchor;
    const double ns = a.ratio * anchor_ns;
    if (std::isfinite(a.low) && std::isfinite(a.high) && a.high > a.low) return Observation{&c, ns, a.low * anchor_ns, a.high * anchor_ns};
    return Observation{&c, ns, ns * c.ci_low_ns / c.median_ns, ns * c.ci_high_ns / c.median_ns};
}

// The fit's observations on one basis for all its cases: the anchor where
// every case has a ratio to it, else the measured time.
std::pair<std::vector<Observation>, CostBasis> observations(const std::vector<const CaseResult*>& cases, double anchor_ns) {
    std::vector<Observation> on;
    for (const CaseResult* c : cases)
        if (const auto o = on_anchor(*c, anchor_ns)) on.push_back(*o);
    if (on.size() == cases.size()) return {on, CostBasis::anchor};
    on.clear();
    for (const CaseResult* c : cases) on.push_back({c, c->median_ns, c->ci_low_ns, c->ci_high_ns});
    return {on, CostBasis::time};
}

// An observation's weight: the inverse square of its CI's half-width, since
// times over a sweep differ 50-fold and so does their noise; equal weights
// where any has no interval (an exact simulation, a hand-made file).
std::vector<double> weights_of(const std::vector<Observation>& obs) {
    std::vector<double> w;
    for (const Observation& o : obs) w.push_back(std::pow((o.high - o.low) / 2, -2));
    if (std::ranges::any_of(w, [](double x) { return !std::isfinite(x); })) std::ranges::fill(w, 1.0);
    return w;
}

// The cases a fit over `obs` rests on: those of weight above 0. A case whose
// interval is unbounded ([0, infinity]: too few samples for one) weighs 0; it
// is predicted like any, but it is none of the fit's observations: not in
// its terms, its count or its degrees of freedom.
std::vector<const CaseResult*> weighted_cases(const std::vector<Observation>& obs) {
    const std::vector<double> w = weights_of(obs);
    std::vector<const CaseResult*> cases;
    for (std::size_t i = 0; i < obs.size(); ++i)
        if (w[i] > 0) cases.push_back(obs[i].c);
    return cases;
}

// The fit's design, one row of regressors per observation, solved by
// weighted least squares (results/weighted_least_squares.hpp): nullopt where
// its columns are too nearly collinear to tell the terms apart.
std::optional<LeastSquares> least_squares(const std::vector<Observation>& obs, const std::vector<CostTermKind>& terms) {
    Matrix x;
    std::vector<double> y;
    for (const Observation& o : obs) {
        x.emplace_back();
        for (const CostTermKind kind : terms) x.back().push_back(regressor(kind, *o.c));
        y.push_back(o.ns);
    }
    return weighted_least_squares(x, y, weights_of(obs));
}

double predict(const LeastSquares& s, const std::vector<CostTermKind>& terms, const CaseResult& c) {
    double y = 0;
    for (std::size_t j = 0; j < terms.size(); ++j) y += s.beta[j] * regressor(terms[j], c);
    return y;
}

// Each case predicted by a fit without it, where the rest still determine every term.
void hold_out(const std::vector<Observation>& obs, const std::vector<CostTermKind>& terms, CostFit& fit) {
    for (std::size_t i = 0; i < obs.size(); ++i) {
        std::vector<Observation> others = obs;
        others.erase(others.begin() + static_cast<std::ptrdiff_t>(i));
        const std::vector<const CaseResult*> rest = weighted_cases(others);
        if (rest.size() <= terms.size() || terms_for(rest).size() != terms.size()) continue;
        if (const auto without = least_squares(others, terms)) {
            CaseFit& f = fit.cases[i];
            f.held_out_ns = predict(*without, terms, *obs[i].c);
            fit.held_out_max_error = std::max(fit.held_out_max_error, std::abs(f.held_out_ns - obs[i].ns) / obs[i].ns);
        }
    }
}

std::optional<CostFit> fit_one(const std::vector<const CaseResult*>& cases, double anchor_ns) {
    const auto [obs, basis] = observations(cases, anchor_ns);
    const std::vector<const CaseResult*> fitted = weighted_cases(obs);
    const std::vector<CostTermKind> terms = terms_for(fitted);
    const std::size_t n = fitted.size(), p = terms.size();
    if (n <= p || p == 1) return std::nullopt;  // no slope to fit, or no degree of freedom left for its interval
    const auto s = least_squares(obs, terms);
    if (!s) return std::nullopt;
    CostFit fit{cases.front()->family, cases.front()->scene, cases.front()->variant, basis, {}, {}, 0};
    fit.light_count_in_code = std::ranges::find(terms, CostTermKind::per_fragment_light) != terms.end() &&
                              std::ranges::any_of(cases, &CaseResult::light_count_in_code);
    fit.light_culling = cases.front()->light_culling;
    // The residuals' scale is estimated, not taken from the CIs: the intervals
    // then also hold where the cases' CIs understate the spread between them.
    const std::vector<double> w = weights_of(obs);
    double rss = 0;
    for (std::size_t i = 0; i < obs.size(); ++i) rss += w[i] * std::pow(obs[i].ns - predict(*s, terms, *obs[i].c), 2);
    const double s2 = rss / static_cast<double>(n - p);
    fit.t_quantile = student_t_quantile(0.95, static_cast<double>(n - p));
    fit.covariance = s->unscaled_covariance;
    for (auto& row : fit.covariance)
        for (double& v : row) v *= s2;
    for (std::size_t j = 0; j < p; ++j) {
        const double half = fit.t_quantile * std::sqrt(fit.covariance[j][j]);
        fit.terms.push_back({terms[j], s->beta[j], s->beta[j] - half, s->beta[j] + half});
    }
    for (const Observation& o : obs) {
        CaseFit f{o.c->id, o.ns, predict(*s, terms, *o.c)};
        f.residual = (o.ns - f.predicted_ns) / o.ns;
        const bool outside_ci = f.predicted_ns < o.low || f.predicted_ns > o.high;
        f.unexplained = outside_ci && std::abs(f.residual) > unexplained_residual;
        fit.cases.push_back(f);
    }
    hold_out(obs, terms, fit);
    return fit;
}

}  // namespace

const char* to_string(CostTermKind kind) {
    switch (kind) {
        case CostTermKind::fixed: return "ns";
        case CostTermKind::per_fragment: return "ns/fragment";
        case CostTermKind::per_fragment_light: return "ns/fragment/light";
    }
    return "?";
}

const CostTerm* CostFit::term(CostTermKind kind) const {
    const auto it = std::ranges::find(terms, kind, &CostTerm::kind);
    return it == terms.end() ? nullptr : &*it;
}

FittedTime fitted_time(const CostFit& fit, double fragments, double light_fragments) {
    std::vector<double> x;
    FittedTime at;
    for (const CostTerm& t : fit.terms) {
        x.push_back(regressor(t.kind, fragments, light_fragments));
        at.ns += t.value * x.back();
    }
    double variance = 0;
    for (std::size_t i = 0; i < x.size(); ++i)
        for (std::size_t j = 0; j < x.size(); ++j) variance += x[i] * fit.covariance[i][j] * x[j];
    const double half = fit.t_quantile * std::sqrt(std::max(variance, 0.0));
    at.low = at.ns - half, at.high = at.ns + half;
    return at;
}

const char* to_string(CostBasis basis) {
    switch (basis) {
        case CostBasis::anchor: return "anchor";
        case CostBasis::time: return "time";
    }
    return "?";
}

std::vector<CostFit> fit_cost_models(const std::vector<CaseResult>& cases, double anchor_ns) {
    // Cases timed on another clock or with other draws per frame are fitted
    // apart: their fixed costs differ by construction (glFinish's round
    // trip, submission spread over more draws), not by the code.
    std::map<std::tuple<std::string, std::string, TimerMode, int>, std::vector<const CaseResult*>> by_variant;
    for (const CaseResult& c : cases)
        if (!c.aa_copy && c.counts) by_variant[{c.variant, c.scene, c.clock, c.draws_per_frame}].push_back(&c);
    std::vector<CostFit> fits;
    for (const auto& [key, members] : by_variant)
        if (auto fit = fit_one(members, anchor_ns)) fits.push_back(std::move(*fit));
    return fits;
}

std::vector<PerLightAgreement> same_code_agreement(const std::vector<CostFit>& fits, const std::vector<CaseResult>& cases) {
    // A variant's per-light code: its fragment mix at its fewest lights, every
    // class but the instruction total, which counts the access chains that
    // differ between a default-block array and a block. A culled variant's c
    // is per light shaded (light_fragments), so it compares with its unculled twin.
    const auto code_of = [&](const CostFit& f) -> std::optional<InstructionMix> {
        const CaseResult* fewest = nullptr;
        for (const CaseResult& c : cases)
            if (c.variant == f.variant && c.scene == f.scene && c.instruction_mix && (!fewest || c.lights < fewest->lights)) fewest = &c;
        if (!fewest) return std::nullopt;
        InstructionMix code = fewest->instruction_mix->fragment;
        code.instructions = 0;
        return code;
    };
    std::vector<PerLightAgreement> out;
    for (std::size_t i = 0; i < fits.size(); ++i)
        for (std::size_t j = i + 1; j < fits.size(); ++j) {
            const CostFit &a = fits[i], &b = fits[j];
            const CostTerm *ca = a.term(CostTermKind::per_fragment_light), *cb = b.term(CostTermKind::per_fragment_light);
            if (a.scene != b.scene || a.family != b.family || !ca || !cb || a.light_count_in_code != b.light_count_in_code) continue;
            const auto code_a = code_of(a), code_b = code_of(b);
            if (!code_a || code_a != code_b) continue;
            out.push_back({a.scene, a.variant, b.variant, ca->low <= cb->high && cb->low <= ca->high});
        }
    return out;
}

namespace {

// Least-squares slope of y on x.
double slope(const std::vector<double>& x, const std::vector<double>& y) {
    const double n = static_cast<double>(x.size());
    const double mx = std::accumulate(x.begin(), x.end(), 0.0) / n, my = std::accumulate(y.begin(), y.end(), 0.0) / n;
    double sxy = 0, sxx = 0;
    for (std::size_t i = 0; i < x.size(); ++i) sxy += (x[i] - mx) * (y[i] - my), sxx += (x[i] - mx) * (x[i] - mx);
    return sxx > 0 ? sxy / sxx : 0;
}

}  // namespace

ShaderClockCheck validate_shader_clock(const std::vector<CostFit>& fits, const std::vector<CaseResult>& cases) {
    ShaderClockCheck check;
    std::vector<double> rates;
    for (const CostFit& f : fits) {
        const CostTerm* per_light = f.term(CostTermKind::per_fragment_light);
        if (!per_light || per_light->value <= 0) continue;
        std::vector<double> lights, ticks;
        for (const CaseResult& c : cases)
            if (c.variant == f.variant && c.scene == f.scene && !c.aa_copy && c.clock_ticks_per_fragment > 0)
                lights.push_back(static_cast<double>(c.lights)), ticks.push_back(c.clock_ticks_per_fragment);
        if (lights.size() < 3) continue;
        rates.push_back(slope(lights, ticks) / per_light->value);
    }
    check.sweeps = static_cast<int>(rates.size());
    if (rates.empty()) {
        check.reason = "no clocked light sweep (run --shader-clock over a lights axis on a driver with GL_ARB_shader_clock)";
        return check;
    }
    const auto [low, high] = std::ranges::minmax(rates);
    check.ticks_per_ns_low = low, check.ticks_per_ns_high = high;
    if (check.sweeps < 2) {
        check.reason = "one clocked light sweep: nothing to agree with";
    } else if (low <= 0) {
        check.reason = fmt::format("on some sweep the clock does not rise with the lights (rate {:.3g} ticks/ns)", low);
    } else if (high / low - 1 > clock_agreement) {
        check.reason = fmt::format("its rate differs {:.0f}% between sweeps ({:.3g} to {:.3g} ticks per measured ns), more than {:.0f}%",
                                   100 * (high / low - 1), low, high, 100 * clock_agreement);
    } else {
        check.trusted = true;
        check.reason = fmt::format("{} sweeps agree within {:.0f}% ({:.3g} to {:.3g} ticks per measured ns)", check.sweeps,
                                   100 * (high / low - 1), low, high);
    }
    return check;
}

nlohmann::json to_json(const ShaderClockCheck& c) {
    return {{"sweeps", c.sweeps}, {"ticks_per_ns_low", c.ticks_per_ns_low}, {"ticks_per_ns_high", c.ticks_per_ns_high},
            {"trusted", c.trusted}, {"reason", c.reason}};
}

nlohmann::json to_json(const std::vector<CostFit>& fits) {
    nlohmann::json j = nlohmann::json::array();
    for (const CostFit& f : fits) {
        nlohmann::json e = {{"family", f.family}, {"scene", f.scene}, {"variant", f.variant}, {"basis", to_string(f.basis)},
                            {"held_out_max_error", f.held_out_max_error}, {"light_count_in_code", f.light_count_in_code},
                            {"light_culling", name_of(light_culling_names, f.light_culling)},
                            {"terms", nlohmann::json::array()},
                            {"cases", nlohmann::json::array()}};
        for (const CostTerm& t : f.terms) e["terms"].push_back({{"unit", to_string(t.kind)}, {"value", t.value}, {"low", t.low}, {"high", t.high}, {"determined", t.determined()}});
        for (const CaseFit& c : f.cases)
            e["cases"].push_back({{"id", c.id}, {"measured_ns", c.measured_ns}, {"predicted_ns", c.predicted_ns},
                                  {"held_out_ns", c.held_out_ns}, {"residual", c.residual}, {"unexplained", c.unexplained}});
        j.push_back(std::move(e));
    }
    return j;
}

std::string difference_from_baseline(const CaseResult& c, const CaseResult& baseline, bool clock_trusted) {
    if (c.id == baseline.id) return {};
    std::vector<std::string> parts;
    if (c.counts && baseline.counts) {
        const std::uint64_t fragments = c.counts->fragment_invocations, baseline_fragments = baseline.counts->fragment_invocations;
        const double ratio = static_cast<double>(fragments) / static_cast<double>(baseline_fragments);
        parts.push_back(fragments == baseline_fragments ? "same fragments" : fmt::format("fragments x{:.3f}", ratio));
    }
    if (c.instruction_mix && baseline.instruction_mix) {
        const InstructionMix &a = c.instruction_mix->fragment, &b = baseline.instruction_mix->fragment;
        std::vector<std::string> deltas;
        for (const MixField& f : instruction_mix_fields)
            if (const int d = a.*f.member - b.*f.member; d != 0) deltas.push_back(fmt::format("{:+d} {}", d, f.key));
        parts.push_back(deltas.empty() ? "same fragment code" : fmt::format("{}", fmt::join(deltas, ", ")));
    }
    if (clock_trusted && c.clock_ticks_per_fragment > 0 && baseline.clock_ticks_per_fragment > 0)
        parts.push_back(fmt::format("clock ticks/fragment x{:.3f}", c.clock_ticks_per_fragment / baseline.clock_ticks_per_fragment));
    return fmt::format("{}", fmt::join(parts, "; "));
}

}  // namespace litbench
