// The light-count charts draw the cost model's lines; these tests hold the
// lines to the model on cases that follow it exactly.
#include <gtest/gtest.h>

#include "results/light_sweeps.hpp"

using namespace litbench;

namespace {

struct Truth {
    std::string variant;
    double fixed_ns, ns_per_fragment_light;
};

// A variant's cases on one scene: every light count at each tessellation,
// its time the model's exactly (the CIs a little around it).
std::vector<CaseResult> cases_of(const Truth& truth, const std::vector<int>& light_counts) {
    std::vector<CaseResult> cases;
    for (const auto& [tessellation, fragments] : {std::pair{"8", 1000}, {"32", 4000}})
        for (const int lights : light_counts) {
            CaseResult c;
            const std::string family = "f", scene = "s";
            c.variant = truth.variant, c.family = family, c.scene = scene;
            c.axes = {{"lights", std::to_string(lights)}, {"tessellation", tessellation}};
            c.id = c.variant + "@" + scene + "/lights=" + c.axes["lights"] + "/tessellation=" + tessellation;
            c.fragment_invocations = static_cast<std::uint64_t>(fragments), c.lights = static_cast<std::uint64_t>(lights);
            c.light_fragments = c.fragment_invocations * c.lights;
            c.median_ns = truth.fixed_ns + truth.ns_per_fragment_light * fragments * lights;
            c.ci_low_ns = c.median_ns * 0.99, c.ci_high_ns = c.median_ns * 1.01;
            cases.push_back(c);
        }
    return cases;
}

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
