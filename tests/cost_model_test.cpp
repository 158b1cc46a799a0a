#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "results/cost_model.hpp"
#include "results/run_analysis.hpp"
#include "results/summary_markdown.hpp"
#include "results/weighted_least_squares.hpp"

using namespace litbench;

namespace {

constexpr double fixed_ns = 2e5, per_light_ns = 3.0;
constexpr std::uint64_t fragments = 50000;
const std::vector<int> light_counts = {1, 2, 4, 8, 16, 32, 64};

// A light-count sweep of one variant as a run would record it: each time
// the model's plus multiplicative noise, its CI as wide as that noise.
std::vector<CaseResult> simulated_sweep(std::mt19937& random, double noise) {
    std::normal_distribution<double> relative(0, noise);
    std::vector<CaseResult> cases;
    for (const int lights : light_counts) {
        CaseResult c;
        const std::string variant = "f/v", family = "f", scene = "s";  // copies, not literals: GCC 12's -Wrestrict misfires on those
        c.id = variant + "@" + scene + "/lights=" + std::to_string(lights);
        c.variant = variant, c.family = family, c.scene = scene;
        c.lights = static_cast<std::uint64_t>(lights);
        c.counts = FrameCounts{.fragment_invocations = fragments, .light_fragments = fragments * c.lights};
        const double truth = fixed_ns + per_light_ns * static_cast<double>(fragments) * lights;
        c.median_ns = truth * (1 + relative(random));
        c.ci_low_ns = c.median_ns * (1 - 2 * noise), c.ci_high_ns = c.median_ns * (1 + 2 * noise);
        cases.push_back(c);
    }
    return cases;
}

}  // namespace

// Issue 28, risk 3: cases of one variant timed on two clocks, or with two
// draws per frame, are two fits, never one line through both.
TEST(CostModel, CasesMeasuredDifferentlyAreFittedApart) {
    std::mt19937 random(3);
    std::vector<CaseResult> cases = simulated_sweep(random, 0.01), clocked = simulated_sweep(random, 0.01);
    for (CaseResult& c : clocked) c.clock = TimerMode::plain, c.id += "~gpu";
    cases.insert(cases.end(), clocked.begin(), clocked.end());
    EXPECT_EQ(fit_cost_models(cases).size(), 2u);
    for (CaseResult& c : clocked) c.clock = TimerMode::wall, c.draws_per_frame = 4;
    cases.resize(light_counts.size());
    cases.insert(cases.end(), clocked.begin(), clocked.end());
    EXPECT_EQ(fit_cost_models(cases).size(), 2u);
    for (const CostFit& f : fit_cost_models(cases)) EXPECT_EQ(f.cases.size(), light_counts.size());
}

TEST(CostModel, PerLightIntervalsCoverTheTruthAtTheirLevelAndHeldOutLightCountsArePredicted) {
    std::mt19937 random(18);
    const int runs = 400;
    int covered = 0, predicted_within_10 = 0;
    for (int r = 0; r < runs; ++r) {
        const auto fits = fit_cost_models(simulated_sweep(random, 0.02));
        ASSERT_EQ(fits.size(), 1u);
        const CostTerm* c = fits[0].term(CostTermKind::per_fragment_light);
        ASSERT_NE(c, nullptr);
        EXPECT_EQ(fits[0].term(CostTermKind::per_fragment), nullptr) << "fragments do not vary: a absorbs b";
        covered += c->low <= per_light_ns && per_light_ns <= c->high;
        predicted_within_10 += fits[0].held_out_max_error < 0.10;
    }
    EXPECT_GE(covered, runs * 0.91);
    EXPECT_LE(covered, runs * 0.99);
    EXPECT_GE(predicted_within_10, runs * 0.95);
}

// A light sweep's counts are different groups, measured minutes apart: the
// machine's drift between them (here up to 15%) moves each group's times,
// and the anchor sampled in the same rounds moves with them.
TEST(CostModel, TheAnchorCancelsTheDriftBetweenTheGroupsOfALightSweep) {
    std::mt19937 random(11);
    std::uniform_real_distribution<double> drift(0.85, 1.15);
    constexpr double anchor_ns = 5e6;
    const int runs = 300;
    int anchor_within_10 = 0, time_within_10 = 0, anchor_covered = 0;
    for (int r = 0; r < runs; ++r) {
        std::vector<CaseResult> cases = simulated_sweep(random, 0.01);
        for (CaseResult& c : cases) {
            const double ratio = c.median_ns / anchor_ns;
            c.anchor = AnchorRatio{.ratio = ratio, .low = ratio * 0.98, .high = ratio * 1.02};
            const double d = drift(random);
            c.median_ns *= d, c.ci_low_ns *= d, c.ci_high_ns *= d;
        }
        const auto on_anchor = fit_cost_models(cases, anchor_ns), on_time = fit_cost_models(cases);
        ASSERT_EQ(on_anchor.size(), 1u);
        EXPECT_EQ(on_anchor[0].basis, CostBasis::anchor);
        EXPECT_EQ(on_time[0].basis, CostBasis::time) << "no anchor median: the measured times";
        const CostTerm* c = on_anchor[0].term(CostTermKind::per_fragment_light);
        anchor_covered += c->low <= per_light_ns && per_light_ns <= c->high;
        anchor_within_10 += on_anchor[0].held_out_max_error < 0.10;
        time_within_10 += on_time[0].held_out_max_error < 0.10;
    }
    EXPECT_GE(anchor_covered, runs * 0.91);
    EXPECT_GE(anchor_within_10, runs * 0.95);
    EXPECT_LT(time_within_10, anchor_within_10 - runs / 4) << "the drift the anchor cancels is what a fit of times sees";
    // One case without an anchor ratio (an older file merged in) puts the whole fit on its times.
    std::vector<CaseResult> cases = simulated_sweep(random, 0.01);
    for (CaseResult& c : cases) c.anchor = AnchorRatio{.ratio = c.median_ns / anchor_ns, .low = INFINITY, .high = INFINITY};
    EXPECT_EQ(fit_cost_models(cases, anchor_ns)[0].basis, CostBasis::anchor) << "no interval: the time's relative one";
    cases[2].anchor.reset();
    EXPECT_EQ(fit_cost_models(cases, anchor_ns)[0].basis, CostBasis::time);
}

TEST(CostModel, FlagsTheCaseTheModelDoesNotExplainAndOnlyThat) {
    std::mt19937 random(7);
    std::vector<CaseResult> cases = simulated_sweep(random, 0.005);
    CaseResult& odd = cases[4];
    odd.median_ns *= 1.4, odd.ci_low_ns *= 1.4, odd.ci_high_ns *= 1.4;
    const auto fits = fit_cost_models(cases);
    ASSERT_EQ(fits.size(), 1u);
    for (const CaseFit& f : fits[0].cases) EXPECT_EQ(f.unexplained, f.id == odd.id) << f.id << " residual " << f.residual;
}

TEST(CostModel, FitsFragmentsWhereTheyVaryAndNothingWithoutASlope) {
    std::mt19937 random(3);
    std::vector<CaseResult> cases = simulated_sweep(random, 0.0);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::uint64_t counted = fragments * (1 + i % 3);
        cases[i].counts = FrameCounts{.fragment_invocations = counted, .light_fragments = counted * cases[i].lights};
        cases[i].median_ns = fixed_ns + 0.5 * static_cast<double>(counted) + per_light_ns * static_cast<double>(counted * cases[i].lights);
        cases[i].ci_low_ns = cases[i].ci_high_ns = cases[i].median_ns;
    }
    const auto fits = fit_cost_models(cases);
    ASSERT_EQ(fits.size(), 1u);
    ASSERT_NE(fits[0].term(CostTermKind::per_fragment), nullptr);
    EXPECT_NEAR(fits[0].term(CostTermKind::per_fragment)->value, 0.5, 1e-6);
    EXPECT_NEAR(fits[0].term(CostTermKind::per_fragment_light)->value, per_light_ns, 1e-9);
    EXPECT_NEAR(fits[0].term(CostTermKind::fixed)->value, fixed_ns, 1e-3);
    // One case per variant (a family without axes): no slope, no fit.
    EXPECT_TRUE(fit_cost_models({cases[0]}).empty());
    // Cases without counts (a driver without pipeline statistics) are not fitted.
    for (CaseResult& c : cases) c.counts.reset();
    EXPECT_TRUE(fit_cost_models(cases).empty());
}

namespace {

// The fragment mix of the multilight storages: a uniform array and a UBO read
// their lights as uniforms (their access chains differ, 56 and 58
// instructions); an SSBO reads three of its loads from storage.
constexpr InstructionMix uniform_array_code{.arithmetic = 17, .transcendental = 5, .branches = 2, .loops = 1, .uniform_loads = 7, .instructions = 56};
constexpr InstructionMix ubo_code{.arithmetic = 17, .transcendental = 5, .branches = 2, .loops = 1, .uniform_loads = 7, .instructions = 58};
constexpr InstructionMix ssbo_code{
    .arithmetic = 17, .transcendental = 5, .branches = 2, .loops = 1, .uniform_loads = 4, .storage_loads = 3, .instructions = 60};

struct SweepOf {
    std::string variant;
    double per_light = per_light_ns;  // per light shaded
    InstructionMix code = uniform_array_code;
    LightCulling culling = LightCulling::none;
    bool light_count_in_code = false;
};

// Where lights are culled, the draws shade a share of those drawn that falls
// as more are drawn (a quarter of them plus one kept at every count).
std::uint64_t lights_shaded(const SweepOf& sweep, int drawn) {
    return sweep.culling == LightCulling::none ? static_cast<std::uint64_t>(drawn) : static_cast<std::uint64_t>(1 + drawn / 4);
}

// A variant's light sweep following the model with 1% noise.
std::vector<CaseResult> sweep_of(const SweepOf& sweep, std::mt19937& random) {
    std::normal_distribution<double> relative(0, 0.01);
    std::vector<CaseResult> cases;
    for (const int lights : light_counts) {
        CaseResult c;
        const std::string family = "f", scene = "s";
        c.variant = sweep.variant, c.family = family, c.scene = scene;
        c.id = sweep.variant + "@" + scene + "/lights=" + std::to_string(lights);
        c.lights = static_cast<std::uint64_t>(lights);
        c.light_culling = sweep.culling, c.light_count_in_code = sweep.light_count_in_code;
        c.counts = FrameCounts{.fragment_invocations = fragments, .light_fragments = fragments * lights_shaded(sweep, lights)};
        c.median_ns = (fixed_ns + sweep.per_light * static_cast<double>(c.counts->light_fragments)) * (1 + relative(random));
        c.ci_low_ns = c.median_ns * 0.98, c.ci_high_ns = c.median_ns * 1.02;
        ProgramMix mix;
        mix.fragment = sweep.code;
        c.instruction_mix = mix;
        cases.push_back(c);
    }
    return cases;
}

std::vector<PerLightAgreement> agreement_of(const std::vector<SweepOf>& sweeps, std::mt19937& random) {
    std::vector<CaseResult> cases;
    for (const SweepOf& s : sweeps) {
        const auto sweep = sweep_of(s, random);
        cases.insert(cases.end(), sweep.begin(), sweep.end());
    }
    return same_code_agreement(fit_cost_models(cases), cases);
}

}  // namespace

TEST(CostModel, StoragesWithTheSameMathAndMemoryPerLightAreComparedAndOthersAreNot) {
    std::mt19937 random(7);
    auto found = agreement_of({{"f/array"}, {"f/ubo", per_light_ns, ubo_code}}, random);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_TRUE(found[0].agree);
    found = agreement_of({{"f/array"}, {"f/ubo", 2 * per_light_ns, ubo_code}}, random);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_FALSE(found[0].agree) << "twice the cost per light is a difference the intervals see";
    // Storage loads take another path through the driver than uniform loads.
    EXPECT_TRUE(agreement_of({{"f/array"}, {"f/ssbo", per_light_ns, ssbo_code}}, random).empty());
    // A code per light count is not held to the cost of one code.
    EXPECT_TRUE(agreement_of({{"f/array", per_light_ns, uniform_array_code, LightCulling::none, true}, {"f/ubo", per_light_ns, ubo_code}},
                             random)
                    .empty());
    // A culled variant shades fewer lights than it draws: per light shaded it costs what its unculled twin does.
    found = agreement_of({{"f/ssbo", per_light_ns, ssbo_code}, {"f/ssbo-culled", per_light_ns, ssbo_code, LightCulling::budget}}, random);
    ASSERT_EQ(found.size(), 1u);
    EXPECT_TRUE(found[0].agree);
    const auto fits = fit_cost_models(sweep_of({"f/ssbo-culled", per_light_ns, ssbo_code, LightCulling::budget}, random));
    ASSERT_EQ(fits.size(), 1u);
    EXPECT_NEAR(fits[0].term(CostTermKind::per_fragment_light)->value, per_light_ns, 0.05 * per_light_ns);
    EXPECT_LT(fits[0].held_out_max_error, 0.10);
}

// Where each light count is its own code, the driver may switch code
// generation inside the sweep (llvmpipe unrolls 8 lights, not 16): the fit
// says so, and the summary says its held-out error is not the model's test.
TEST(CostModel, AFitOverACodePerLightCountSaysSo) {
    std::mt19937 random(5);
    std::vector<CaseResult> cases = sweep_of({"f/array", per_light_ns, uniform_array_code, LightCulling::none, true}, random);
    for (CaseResult& c : cases)
        if (c.lights <= 8) c.median_ns -= 0.5 * per_light_ns * fragments * c.lights, c.ci_low_ns = c.median_ns * 0.98, c.ci_high_ns = c.median_ns * 1.02;
    const auto one_code = sweep_of({"f/array-max"}, random);
    cases.insert(cases.end(), one_code.begin(), one_code.end());
    const auto fits = fit_cost_models(cases);
    ASSERT_EQ(fits.size(), 2u);
    const CostFit& per_count = fits[0].variant == "f/array" ? fits[0] : fits[1];
    const CostFit& one = fits[0].variant == "f/array" ? fits[1] : fits[0];
    EXPECT_TRUE(per_count.light_count_in_code);
    EXPECT_FALSE(one.light_count_in_code);
    EXPECT_GT(per_count.held_out_max_error, 0.10) << "a switch of code inside the sweep no line predicts";
    EXPECT_LT(one.held_out_max_error, 0.10);
    RunResults run{.cases = cases};
    run.analysis = analyse_run(run);
    const std::string md = summary_markdown(run);
    EXPECT_NE(md.find("| f/array | s |"), std::string::npos) << md;
    EXPECT_NE(md.find("(a code per light count)"), std::string::npos) << md;
    EXPECT_EQ(to_json(fits).at(per_count.variant == fits[0].variant ? 0 : 1).at("light_count_in_code"), true);
}

// The summary prints terms as the report does (no raw e-notation) and says
// when a term's interval holds 0, so the data do not pin it down.
TEST(CostModel, TheSummaryPrintsReadableTermsAndSaysWhichIntervalsHoldZero) {
    CostFit fit{.family = "f", .scene = "s", .variant = "f/v"};
    fit.terms = {{CostTermKind::fixed, 6.896e6, -4.295e7, 5.674e7}, {CostTermKind::per_fragment, 2.5, 2.25, 2.75}};
    EXPECT_FALSE(fit.terms[0].determined());
    EXPECT_TRUE(fit.terms[1].determined());
    const std::string md = cost_row(fit).terms;
    EXPECT_EQ(md.find("e+0"), std::string::npos) << md;
    EXPECT_NE(md.find("6.9×10^6 [-4.29×10^7, 5.67×10^7]"), std::string::npos) << md;
    EXPECT_NE(md.find("(undetermined: its interval holds 0)"), std::string::npos) << md;
    EXPECT_EQ(md.find("2.5 [2.25, 2.75] ns/fragment (undetermined"), std::string::npos) << md;
    EXPECT_EQ(to_json(std::vector<CostFit>{fit}).at(0).at("terms").at(0).at("determined"), false);
}

// Fragment counts a few apart out of a billion: the per-fragment column is
// the intercept's to within 1e-8, so no data tell a from b * fragments. The
// fit must say it has none, not give a and b of any size that cancel.
TEST(CostModel, ANearlyCollinearDesignIsNoFit) {
    std::mt19937 random(3);
    std::vector<CaseResult> cases = simulated_sweep(random, 0.01);
    for (std::size_t i = 0; i < cases.size(); ++i) {
        const std::uint64_t counted = 1'000'000'000 + i;
        cases[i].counts = FrameCounts{.fragment_invocations = counted, .light_fragments = counted * cases[i].lights};
    }
    const auto fits = fit_cost_models(cases);
    EXPECT_TRUE(fits.empty()) << "a = " << fits.at(0).term(CostTermKind::fixed)->value
                              << " ns, b = " << fits.at(0).term(CostTermKind::per_fragment)->value << " ns/fragment";
}

// The solver's rank test, at either side of its tolerance: columns 1e-5
// apart are a poorly determined design it still solves exactly (y = 2 + 3 x),
// 1e-9 apart one it refuses; a row of weight 0 takes no part.
TEST(CostModel, TheSolverRefusesOnlyDesignsPastItsRankTolerance) {
    const auto design = [](double apart) {
        Matrix x;
        for (int i = 0; i < 5; ++i) x.push_back({1.0, 1.0 + apart * i});
        return x;
    };
    const auto y_of = [](const Matrix& x) {
        std::vector<double> y;
        for (const auto& row : x) y.push_back(2 + 3 * row[1]);
        return y;
    };
    const std::vector<double> w = {1, 2, 1, 2, 1};
    const auto solved = weighted_least_squares(design(1e-5), y_of(design(1e-5)), w);
    ASSERT_TRUE(solved.has_value());
    EXPECT_NEAR(solved->beta[0], 2, 1e-6);
    EXPECT_NEAR(solved->beta[1], 3, 1e-6);
    EXPECT_FALSE(weighted_least_squares(design(1e-9), y_of(design(1e-9)), w).has_value());
    Matrix x = design(1);
    std::vector<double> y = y_of(x);
    x.push_back({1, 100}), y.push_back(-1e9);
    const auto weightless_row = weighted_least_squares(x, y, {1, 2, 1, 2, 1, 0});
    ASSERT_TRUE(weightless_row.has_value());
    EXPECT_NEAR(weightless_row->beta[1], 3, 1e-9);
}
// A case without an interval ([0, infinity]: too few samples for one) weighs
// nothing in the fit, so it must not count in its degrees of freedom either:
// three of them would take t from 5 to 8 degrees of freedom and divide the
// residuals' scale by 8, narrowing every interval.
TEST(CostModel, CasesWithoutAnIntervalDoNotCountInTheDegreesOfFreedom) {
    std::mt19937 random(5);
    const std::vector<CaseResult> sweep = simulated_sweep(random, 0.02);
    std::vector<CaseResult> with_unweighted = sweep;
    for (std::size_t i = 0; i < 3; ++i) {
        CaseResult c = sweep[i];
        c.id += "~few-samples", c.median_ns *= 1.3, c.ci_low_ns = 0, c.ci_high_ns = INFINITY;
        with_unweighted.push_back(c);
    }
    const auto alone = fit_cost_models(sweep), with = fit_cost_models(with_unweighted);
    ASSERT_EQ(alone.size(), 1u);
    ASSERT_EQ(with.size(), 1u);
    ASSERT_EQ(with[0].terms.size(), alone[0].terms.size());
    for (std::size_t j = 0; j < alone[0].terms.size(); ++j) {
        const CostTerm &a = alone[0].terms[j], &w = with[0].terms[j];
        const double width = a.high - a.low;
        EXPECT_NEAR(w.value, a.value, 1e-9 * width) << to_string(a.kind);
        EXPECT_NEAR(w.high - w.low, width, 1e-9 * width) << to_string(a.kind) << ": the interval is the weighted cases' alone";
    }
    EXPECT_EQ(with[0].cases.size(), with_unweighted.size()) << "every case is still predicted";
    // Fragments that vary only on a case of weight 0 are no term of the fit.
    with_unweighted.back().counts->fragment_invocations *= 2, with_unweighted.back().counts->light_fragments *= 2;
    const auto varied = fit_cost_models(with_unweighted);
    ASSERT_EQ(varied.size(), 1u);
    EXPECT_EQ(varied[0].term(CostTermKind::per_fragment), nullptr);
}
