#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "results/cost_model.hpp"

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
        c.fragment_invocations = fragments, c.lights = static_cast<std::uint64_t>(lights);
        const double truth = fixed_ns + per_light_ns * static_cast<double>(fragments) * lights;
        c.median_ns = truth * (1 + relative(random));
        c.ci_low_ns = c.median_ns * (1 - 2 * noise), c.ci_high_ns = c.median_ns * (1 + 2 * noise);
        cases.push_back(c);
    }
    return cases;
}

}  // namespace

TEST(CostModel, TQuantilesMatchTheTables) {
    // Student's t, 97.5th percentile (e.g. NIST/SEMATECH e-Handbook, table 1.3.6.7.2).
    EXPECT_NEAR(t_quantile_975(1), 12.706, 1e-3);
    EXPECT_NEAR(t_quantile_975(3), 3.182, 5e-3);
    EXPECT_NEAR(t_quantile_975(5), 2.571, 1e-3);
    EXPECT_NEAR(t_quantile_975(30), 2.042, 1e-3);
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
        cases[i].fragment_invocations = fragments * (1 + i % 3);
        cases[i].median_ns = fixed_ns + 0.5 * static_cast<double>(cases[i].fragment_invocations) +
                             per_light_ns * static_cast<double>(cases[i].fragment_invocations * cases[i].lights);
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
    for (CaseResult& c : cases) c.fragment_invocations = 0;
    EXPECT_TRUE(fit_cost_models(cases).empty());
}

namespace {

// A variant's light sweep following the model with 1% noise, its fragment
// stage's mix given: `instructions` apart, the same math and loads per light.
std::vector<CaseResult> sweep_of(const std::string& variant, double per_light, int instructions, LightCulling culling,
                                 std::mt19937& random) {
    std::normal_distribution<double> relative(0, 0.01);
    std::vector<CaseResult> cases;
    for (const int lights : light_counts) {
        CaseResult c;
        const std::string family = "f", scene = "s";
        c.variant = variant, c.family = family, c.scene = scene;
        c.id = variant + "@" + scene + "/lights=" + std::to_string(lights);
        c.fragment_invocations = fragments, c.lights = static_cast<std::uint64_t>(lights);
        c.light_culling = culling;
        c.median_ns = (fixed_ns + per_light * static_cast<double>(fragments) * lights) * (1 + relative(random));
        c.ci_low_ns = c.median_ns * 0.98, c.ci_high_ns = c.median_ns * 1.02;
        ProgramMix mix;
        mix.fragment = {.arithmetic = 17, .transcendental = 5, .branches = 2, .loops = 1, .uniform_loads = 7, .instructions = instructions};
        c.instruction_mix = mix;
        cases.push_back(c);
    }
    return cases;
}

std::vector<PerLightAgreement> agreement_of(const std::vector<std::vector<CaseResult>>& sweeps) {
    std::vector<CaseResult> cases;
    for (const auto& s : sweeps) cases.insert(cases.end(), s.begin(), s.end());
    return same_code_agreement(fit_cost_models(cases), cases);
}

}  // namespace

TEST(CostModel, StoragesWithTheSameMathPerLightAreComparedAndCulledVariantsAreNot) {
    std::mt19937 random(7);
    // Two storages: their access chains differ (56 and 60 instructions), the math and loads do not.
    auto found = agreement_of({sweep_of("f/array", per_light_ns, 56, LightCulling::none, random),
                               sweep_of("f/ssbo", per_light_ns, 60, LightCulling::none, random)});
    ASSERT_EQ(found.size(), 1u);
    EXPECT_TRUE(found[0].agree);
    found = agreement_of({sweep_of("f/array", per_light_ns, 56, LightCulling::none, random),
                          sweep_of("f/ssbo", 2 * per_light_ns, 60, LightCulling::none, random)});
    ASSERT_EQ(found.size(), 1u);
    EXPECT_FALSE(found[0].agree) << "twice the cost per light is a difference the intervals see";
    // A culled variant shades fewer lights than it draws: it is not held to the same cost.
    EXPECT_TRUE(agreement_of({sweep_of("f/ssbo", per_light_ns, 60, LightCulling::none, random),
                              sweep_of("f/ssbo-culled", per_light_ns / 4, 60, LightCulling::budget, random)})
                    .empty());
}
