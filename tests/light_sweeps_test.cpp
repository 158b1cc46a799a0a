// The light-count charts draw the cost model's lines; these tests hold the
// lines to the model on cases that follow it exactly, their crossovers to
// the lines' intervals on cases scattered about it, and those intervals to
// their coverage by simulation.
#include <random>

#include <gtest/gtest.h>

#include "results/light_sweeps.hpp"

using namespace litbench;

namespace {

struct Truth {
    std::string variant;
    double fixed_ns, ns_per_fragment_light;
};

double true_ns(const Truth& truth, int fragments, int lights) { return truth.fixed_ns + truth.ns_per_fragment_light * fragments * lights; }

// A variant's case at `lights` and `tessellation`, measured at `ns` (its CI
// 1% either side unless given).
CaseResult case_at(const Truth& truth, int lights, const std::string& tessellation, int fragments, double ns, double ci_half = 0) {
    CaseResult c;
    const std::string family = "f", scene = "s";
    c.variant = truth.variant, c.family = family, c.scene = scene;
    c.axes = {{"lights", std::to_string(lights)}, {"tessellation", tessellation}};
    c.id = c.variant + "@" + scene + "/lights=" + c.axes["lights"] + "/tessellation=" + tessellation;
    c.lights = static_cast<std::uint64_t>(lights);
    c.counts = FrameCounts{.fragment_invocations = static_cast<std::uint64_t>(fragments), .light_fragments = static_cast<std::uint64_t>(fragments) * c.lights};
    c.median_ns = ns;
    if (ci_half == 0) ci_half = 0.01 * ns;
    c.ci_low_ns = ns - ci_half, c.ci_high_ns = ns + ci_half;
    return c;
}

// A variant's cases on one scene: every light count at each tessellation,
// its time the model's exactly (the CIs a little around it).
std::vector<CaseResult> cases_of(const Truth& truth, const std::vector<int>& light_counts) {
    std::vector<CaseResult> cases;
    for (const auto& [tessellation, fragments] : {std::pair{"8", 1000}, {"32", 4000}})
        for (const int lights : light_counts) cases.push_back(case_at(truth, lights, tessellation, fragments, true_ns(truth, fragments, lights)));
    return cases;
}

// Two variants on one series of 1, 8, 64 and 512 lights at 1000 fragments,
// each case off its model by the share in `scatter`: the residuals the
// lines' intervals are made from.
const std::vector<int> scattered_lights{1, 8, 64, 512};
std::vector<CaseResult> scattered_pair(const Truth& p, const Truth& q) {
    const std::vector<double> scatter{0.005, -0.005, -0.005, 0.005};
    std::vector<CaseResult> cases;
    for (const Truth& truth : {p, q})
        for (std::size_t i = 0; i < scattered_lights.size(); ++i)
            cases.push_back(case_at(truth, scattered_lights[i], "8", 1000, true_ns(truth, 1000, scattered_lights[i]) * (1 + scatter[i])));
    return cases;
}

// Both pairs cross inside 1 to 512 lights. Apart at both ends: steep
// (1e6 + 2000 L) and flat (1.1e6 + 1000 L) cross at 100 lights, 10% apart at
// 1 light and 25% at 512. Close at one end: steep and nearly (1.01e6 +
// 1000 L) cross at 10 lights, 0.9% apart at 1 light, where a 0.5% scatter
// over 2 degrees of freedom leaves each line's interval about ±1.7% wide.
const Truth steep{"f/steep", 1e6, 2.0}, flat{"f/flat", 1.1e6, 1.0}, nearly{"f/nearly", 1.01e6, 1.0};

std::vector<CaseResult> two_variants(const std::vector<int>& light_counts) {
    // steep: cheaper with few lights; flat: cheaper with many. At 1000
    // fragments they cross where 1e6 + 2000 L = 1.1e6 + 1000 L: L = 100.
    std::vector<CaseResult> cases = cases_of({"f/steep", 1e6, 2.0}, light_counts);
    const std::vector<CaseResult> flat = cases_of({"f/flat", 1.1e6, 1.0}, light_counts);
    cases.insert(cases.end(), flat.begin(), flat.end());
    return cases;
}

const SweepLine& line_of(const LightSweep& sweep, const std::string& variant) {
    const auto it = std::ranges::find(sweep.lines, variant, &SweepLine::variant);
    EXPECT_NE(it, sweep.lines.end()) << variant;
    return *it;
}

}  // namespace

TEST(LightSweeps, EachSeriesLineIsTheModelAtItsFragmentCount) {
    const std::vector<CaseResult> cases = two_variants({1, 8, 64, 512});
    const std::vector<LightSweep> sweeps = light_sweeps(fit_cost_models(cases), cases);
    ASSERT_EQ(sweeps.size(), 2u) << "one series per tessellation";
    for (const LightSweep& s : sweeps) {
        const double fragments = s.axes.at("tessellation") == "8" ? 1000 : 4000;
        EXPECT_EQ(s.axes.count("lights"), 0u) << "the series' own axis is not among the fixed ones";
        EXPECT_DOUBLE_EQ(s.fewest_lights, 1);
        EXPECT_DOUBLE_EQ(s.most_lights, 512);
        EXPECT_NEAR(line_of(s, "f/steep").per_light_ns, 2.0 * fragments, 1e-6 * fragments);
        EXPECT_NEAR(line_of(s, "f/flat").per_light_ns, 1.0 * fragments, 1e-6 * fragments);
        EXPECT_NEAR(line_of(s, "f/steep").fixed_ns, 1e6, 1);
        EXPECT_NEAR(line_of(s, "f/flat").fixed_ns, 1.1e6, 1);
        EXPECT_LE(line_of(s, "f/steep").per_light_low, line_of(s, "f/steep").per_light_ns);
        EXPECT_GE(line_of(s, "f/steep").per_light_high, line_of(s, "f/steep").per_light_ns);
    }
}

TEST(LightSweeps, CrossoversInsideTheMeasuredRangeNameWhichIsFasterBelow) {
    const std::vector<CaseResult> cases = two_variants({1, 8, 64, 512});
    const std::vector<LightSweep> sweeps = light_sweeps(fit_cost_models(cases), cases);
    const auto at_8 = std::ranges::find_if(sweeps, [](const LightSweep& s) { return s.axes.at("tessellation") == "8"; });
    ASSERT_NE(at_8, sweeps.end());
    ASSERT_EQ(at_8->crossovers.size(), 1u);
    EXPECT_NEAR(at_8->crossovers[0].lights, 100, 1e-6);
    EXPECT_NEAR(at_8->crossovers[0].time_ns, 1.2e6, 1);
    EXPECT_EQ(at_8->crossovers[0].a, "f/steep") << "the steeper line is the faster one before they cross";
    EXPECT_EQ(at_8->crossovers[0].b, "f/flat");
    // At 4000 fragments they cross at 1e5 / 4000 = 25 lights, also inside.
    const auto at_32 = std::ranges::find_if(sweeps, [](const LightSweep& s) { return s.axes.at("tessellation") == "32"; });
    ASSERT_EQ(at_32->crossovers.size(), 1u);
    EXPECT_NEAR(at_32->crossovers[0].lights, 25, 1e-6);

    const std::vector<CaseResult> few = two_variants({1, 2, 4, 8});
    for (const LightSweep& s : light_sweeps(fit_cost_models(few), few))
        EXPECT_TRUE(s.crossovers.empty()) << "lines that would cross past the measured range do not";
}

TEST(LightSweeps, NoSeriesWithoutTwoLightCountsAndNoLineForACopy) {
    const std::vector<CaseResult> one = two_variants({8});
    EXPECT_TRUE(light_sweeps(fit_cost_models(one), one).empty());

    std::vector<CaseResult> cases = two_variants({1, 8, 64, 512});
    for (CaseResult& c : cases)
        if (c.variant == "f/flat") c.aa_copy = true;
    for (const LightSweep& s : light_sweeps(fit_cost_models(cases), cases)) {
        ASSERT_EQ(s.lines.size(), 1u);
        EXPECT_EQ(s.lines[0].variant, "f/steep");
    }
}

// A variant whose light counts are several codes is not one line: no line
// for it, and so no crossover claimed from one.
TEST(LightSweeps, NoLineAndNoCrossoverForAVariantThatCompilesItsLightCountIn) {
    std::vector<CaseResult> cases = two_variants({1, 8, 64, 512});
    for (CaseResult& c : cases)
        if (c.variant == "f/flat") c.light_count_in_code = true;
    const std::vector<LightSweep> sweeps = light_sweeps(fit_cost_models(cases), cases);
    ASSERT_EQ(sweeps.size(), 2u);
    for (const LightSweep& s : sweeps) {
        ASSERT_EQ(s.lines.size(), 1u);
        EXPECT_EQ(s.lines[0].variant, "f/steep");
        EXPECT_TRUE(s.crossovers.empty());
    }
}

TEST(LightSweeps, ACrossoverIsKeptOnlyWhereTheLinesAreApartAtTheFewestAndTheMostLights) {
    const std::vector<CaseResult> apart = scattered_pair(steep, flat);
    const std::vector<LightSweep> kept = light_sweeps(fit_cost_models(apart), apart);
    ASSERT_EQ(kept.size(), 1u);
    ASSERT_EQ(kept[0].crossovers.size(), 1u) << "lines apart beyond their intervals at both ends";
    EXPECT_EQ(kept[0].crossovers[0].a, "f/steep");
    EXPECT_NEAR(kept[0].crossovers[0].lights, 100, 20) << "the fitted lines' crossing, near the true one";

    const std::vector<CaseResult> close = scattered_pair(steep, nearly);
    const std::vector<LightSweep> dropped = light_sweeps(fit_cost_models(close), close);
    ASSERT_EQ(dropped.size(), 1u);
    ASSERT_EQ(dropped[0].lines.size(), 2u);
    EXPECT_TRUE(dropped[0].crossovers.empty()) << "the fitted lines cross at about 10 lights, but at 1 light their intervals "
                                                  "overlap: nothing says which is faster there";
}

TEST(LightSweeps, EachLineCarriesItsIntervalFromTheFewestToTheMostLights) {
    const std::vector<CaseResult> close = scattered_pair(steep, nearly);
    const LightSweep sweep = light_sweeps(fit_cost_models(close), close).at(0);
    for (const SweepLine& l : sweep.lines) {
        ASSERT_EQ(l.band.size(), static_cast<std::size_t>(band_points));
        EXPECT_DOUBLE_EQ(l.band.front().lights, 1);
        EXPECT_DOUBLE_EQ(l.band.back().lights, 512);
        for (const BandPoint& p : l.band) {
            EXPECT_NEAR(p.time.ns, l.fixed_ns + l.per_light_ns * p.lights, 1e-6 * p.time.ns) << "the band is around the line";
            EXPECT_LT(p.time.low, p.time.ns) << "the scattered cases leave the line uncertain";
            EXPECT_GT(p.time.high, p.time.ns);
        }
    }
    // Why the crossover went: the lines' intervals overlap at 1 light, not at 512.
    const FittedTime s1 = line_of(sweep, "f/steep").band.front().time, n1 = line_of(sweep, "f/nearly").band.front().time;
    const FittedTime s512 = line_of(sweep, "f/steep").band.back().time, n512 = line_of(sweep, "f/nearly").band.back().time;
    EXPECT_TRUE(s1.high >= n1.low && n1.high >= s1.low) << "at 1 light: [" << s1.low << ", " << s1.high << "] and [" << n1.low << ", " << n1.high << "]";
    EXPECT_GT(s512.low, n512.high) << "at 512 lights the steep line is the slower beyond doubt";
}

TEST(LightSweeps, AKeptCrossoverSpansTheLightCountsWhereTheLinesIntervalsOverlap) {
    const std::vector<CaseResult> apart = scattered_pair(steep, flat);
    const LightSweep sweep = light_sweeps(fit_cost_models(apart), apart).at(0);
    ASSERT_EQ(sweep.crossovers.size(), 1u);
    const SweepCrossover& x = sweep.crossovers[0];
    EXPECT_LT(x.lights_low, x.lights);
    EXPECT_GT(x.lights_high, x.lights);
    EXPECT_GT(x.lights_low, sweep.fewest_lights);
    EXPECT_LT(x.lights_high, sweep.most_lights);
    // Just outside the span, the lines are apart; just inside, they overlap.
    const auto model = fit_cost_models(apart);
    const auto fit_of = [&](const std::string& v) { return *std::ranges::find(model, v, &CostFit::variant); };
    const auto apart_at = [&](double lights) {
        const FittedTime s = fitted_time(fit_of("f/steep"), 1000, 1000 * lights), f = fitted_time(fit_of("f/flat"), 1000, 1000 * lights);
        return s.high < f.low || f.high < s.low;
    };
    EXPECT_TRUE(apart_at(x.lights_low * 0.99) && apart_at(x.lights_high * 1.01));
    EXPECT_FALSE(apart_at(x.lights_low * 1.01) || apart_at(x.lights_high * 0.99));
}

// The line's interval is the fitted time's at a light count, from the fit's
// covariance: over sweeps simulated with normal noise about a known line, it
// holds the true time in 95% of them at the fewest and the most lights
// (measured: 94.3% and 94.5%). The terms' half-widths added, which ignore
// that the fixed cost and the slope are estimated together, would hold it
// in about 99% at 512 lights.
TEST(LightSweeps, TheLinesIntervalHoldsTheTrueTimeIn95PercentOfSimulatedSweeps) {
    std::mt19937_64 random(31);
    std::normal_distribution<double> noise(0, 2e4);
    const int sweeps = 2000;
    int held_fewest = 0, held_most = 0;
    for (int n = 0; n < sweeps; ++n) {
        std::vector<CaseResult> cases;
        for (const int lights : scattered_lights)  // equal CIs: equal weights, under which the t interval is exact
            cases.push_back(case_at(steep, lights, "8", 1000, true_ns(steep, 1000, lights) + noise(random), 4e4));
        const std::vector<LightSweep> found = light_sweeps(fit_cost_models(cases), cases);
        ASSERT_EQ(found.size(), 1u);
        const std::vector<BandPoint>& band = found[0].lines.at(0).band;
        const auto holds = [](const BandPoint& p, double truth) { return p.time.low <= truth && truth <= p.time.high; };
        held_fewest += holds(band.front(), true_ns(steep, 1000, 1));
        held_most += holds(band.back(), true_ns(steep, 1000, 512));
    }
    // 95% of 2000: the binomial's sd is 0.5%, so 93% to 97% is four of them.
    EXPECT_NEAR(held_fewest / double(sweeps), 0.95, 0.02);
    EXPECT_NEAR(held_most / double(sweeps), 0.95, 0.02);
}
