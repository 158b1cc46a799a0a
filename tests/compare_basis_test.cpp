// compare (results/compare_runs.hpp): the verdict on one ratio, then the
// choice of basis and its verdicts on it, from synthetic results: what two
// runs would hold, with the truth known.
#include <algorithm>
#include <cmath>
#include <random>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "results/compare_runs.hpp"
#include "synthetic_run.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

// A run whose machine ran `speed` times slower than usual: every absolute
// time moves, the ratios to the baseline and to the anchor do not.
RunResults run(double speed, double member_cost, const std::string& baseline_hash, const std::string& anchor_hash, unsigned seed) {
    std::mt19937 random(seed);
    std::lognormal_distribution<double> noise(0.0, 0.03);
    RunResults r;
    r.context.anchor = AnchorRecord{.hash = anchor_hash, .median_ns = 5e6 * speed};
    for (const auto& [id, cost, hash] : {std::tuple{"f/base@s", 1.0, baseline_hash}, std::tuple{"f/member@s", member_cost, std::string("m")}}) {
        CaseResult c;
        c.id = id, c.baseline = "f/base@s", c.source_hash = hash, c.visits = 2;
        for (int i = 0; i < 40; ++i) {
            c.samples_ns.push_back(10e6 * cost * speed * noise(random));
            c.sample_visits.push_back(i / 20);
        }
        for (int i = 0; i < 20; ++i) {
            if (c.id != c.baseline) c.ratio_blocks.push_back(cost * noise(random));
            c.anchor_blocks.push_back(2 * cost * noise(random));
            c.block_visits.push_back(i / 10);
        }
        c.median_ns = 10e6 * cost * speed;
        r.cases.push_back(c);
    }
    return r;
}

const BenchmarkComparison& find(const RunComparison& cmp, const std::string& id) {
    for (const auto& c : cmp.common)
        if (c.id == id) return c;
    throw std::runtime_error("no " + id);
}

}  // namespace

namespace {

// A ratio with its 95% interval, from a log-scale spread with many degrees of freedom.
Ratio ratio(double value, double low, double high) {
    return {.value = value, .ci = {low, high}, .log_se = std::log(high / low) / (2 * 1.96), .df = 1000};
}

}  // namespace

TEST(CompareRuns, VerdictsNeedSignificanceAndAnEffect) {
    const CompareSettings s;
    EXPECT_EQ(judge(ratio(1.10, 1.07, 1.13), s), Verdict::slower);
    EXPECT_EQ(judge(ratio(0.90, 0.87, 0.93), s), Verdict::faster);
    EXPECT_EQ(judge(ratio(1.01, 1.005, 1.015), s), Verdict::same) << "significant but under the 2% floor";
    EXPECT_EQ(judge(ratio(1.00, 0.98, 1.02), s), Verdict::same);
    EXPECT_EQ(judge(ratio(1.10, 0.95, 1.30), s), Verdict::unsure);
    EXPECT_EQ(judge(ratio(1.05, 1.03, 1.08), s), Verdict::slower) << "the interval decides, not the rank test";
}

// SAME is equivalence within the floor (the 90% interval inside +-2%), not
// "the estimate within the floor and the 95% interval within twice it".
TEST(CompareRuns, SameIsEquivalenceWithinTheFloor) {
    const CompareSettings s;
    EXPECT_EQ(judge(ratio(1.00, 0.965, 1.035), s), Verdict::unsure) << "its 90% interval reaches 2.9% past 1";
    EXPECT_EQ(judge(ratio(1.015, 1.00, 1.03), s), Verdict::unsure) << "its 90% interval reaches 1.028";
    EXPECT_EQ(judge(ratio(1.005, 0.99, 1.02), s), Verdict::same);
    EXPECT_EQ(judge({.value = 1.0, .ci = {0.999, 1.001}}, s), Verdict::unsure) << "no spread known: no equivalence claimed";
    EXPECT_TRUE(equivalent(ratio(1.00, 0.965, 1.035), 0.04));
}

// The machine ran 30% slower in the second run: no verdict may say so.
TEST(CompareBasis, AMachineThatMovedIsNotACodeChange) {
    const RunComparison cmp = compare_runs(run(1.0, 1.0, "b", "a", 1), run(1.3, 1.0, "b", "a", 2), {});
    EXPECT_TRUE(cmp.anchors_match);
    EXPECT_DOUBLE_EQ(cmp.anchor_after_ns / cmp.anchor_before_ns, 1.3);
    EXPECT_EQ(find(cmp, "f/member@s").basis, Basis::baseline);
    EXPECT_EQ(find(cmp, "f/base@s").basis, Basis::sibling);  // a baseline has no ratio to itself: it is judged against its member
    EXPECT_EQ(find(cmp, "f/base@s").reference, "f/member@s");
    for (const auto& c : cmp.common) EXPECT_NE(c.verdict, Verdict::slower) << c.id;
}

TEST(CompareBasis, ARealSlowdownIsSeenOnTheRatioToTheBaseline) {
    const RunComparison cmp = compare_runs(run(1.0, 1.0, "b", "a", 1), run(1.2, 1.08, "b", "a", 2), {});
    const BenchmarkComparison& member = find(cmp, "f/member@s");
    EXPECT_EQ(member.basis, Basis::baseline);
    EXPECT_EQ(member.verdict, Verdict::slower);
    EXPECT_NEAR(member.ratio.value, 1.08, 0.03);
}

// The member's only sibling is the baseline, whose GLSL changed: the anchor;
// the baseline still has its unchanged member to be judged against.
TEST(CompareBasis, AChangedBaselineFallsBackToTheAnchorAndDifferentAnchorsToTime) {
    const RunComparison changed = compare_runs(run(1.0, 1.0, "b", "a", 1), run(1.0, 1.0, "b2", "a", 2), {});
    EXPECT_EQ(find(changed, "f/member@s").basis, Basis::anchor);
    EXPECT_EQ(find(changed, "f/base@s").basis, Basis::sibling);
    const RunComparison other_anchor = compare_runs(run(1.0, 1.0, "b", "a", 1), run(1.0, 1.0, "b2", "a2", 2), {});
    EXPECT_FALSE(other_anchor.anchors_match);
    EXPECT_EQ(find(other_anchor, "f/member@s").basis, Basis::time);
    RunResults before = run(1.0, 1.0, "b", "a", 1), after = run(1.0, 1.0, "b2", "a2", 2);
    for (RunResults* r : {&before, &after}) r->cases.back().source_hash += "'";  // no unchanged member left
    before.cases.back().source_hash = "m0";
    EXPECT_EQ(find(compare_runs(before, after, {}), "f/base@s").basis, Basis::time);
}

// Results written before visits and anchors: one cluster, on absolute time.
TEST(CompareBasis, OlderResultsAreComparedOnTime) {
    RunResults before = run(1.0, 1.0, "", "", 1), after = run(1.0, 1.0, "", "", 2);
    for (RunResults* r : {&before, &after}) {
        r->context = RunContext{};
        for (CaseResult& c : r->cases) c.sample_visits.clear(), c.ratio_blocks.clear(), c.anchor_blocks.clear(), c.block_visits.clear();
    }
    const RunComparison cmp = compare_runs(before, after, {});
    for (const auto& c : cmp.common) {
        EXPECT_EQ(c.basis, Basis::time);
        EXPECT_NE(c.verdict, Verdict::slower);
    }
}

TEST(CompareBasis, RunsThatBatchedACaseDifferentlyGiveNoVerdict) {
    RunResults before = run(1.0, 1.0, "b", "a", 1), after = run(1.0, 1.2, "b", "a", 2);
    for (CaseResult& c : after.cases) c.frames_per_sample = 2;
    const RunComparison cmp = compare_runs(before, after, {});
    for (const auto& c : cmp.common) {
        EXPECT_EQ(c.verdict, Verdict::unsure) << c.id;
        EXPECT_NE(c.caveat.find("1 vs 2"), std::string::npos) << c.caveat;
    }
}

// A GPU timer and the wall clock, or one draw per frame and several: times
// measured differently are not a change in the code (issue 28, risk 3).
TEST(CompareBasis, RunsThatTimedACaseOnAnotherClockOrWorkGiveNoVerdict) {
    RunResults before = run(1.0, 1.0, "b", "a", 1), clocked = run(1.0, 1.2, "b", "a", 2), drawn = clocked;
    for (CaseResult& c : clocked.cases) c.clock = TimerMode::plain;
    for (CaseResult& c : drawn.cases) c.draws_per_frame = 8;
    for (const auto& [after, said] : {std::pair{&clocked, "clock wall-clock vs gl-timer"}, {&drawn, "1 vs 8 draws per frame"}})
        for (const auto& c : compare_runs(before, *after, {}).common) {
            EXPECT_EQ(c.verdict, Verdict::unsure) << c.id;
            EXPECT_EQ(c.caveat, said);
        }
}

namespace {

// One run of `cases` members of one group, each ratio to the baseline
// measured in `visits` visits of `blocks` blocks: every visit off by its own few per
// cent (tau: code placement, layout), every block noisy on top (sigma).
// `slow` is the true ratio of the first member; the others are 1.
struct VisitNoise {
    double tau = 0.02, sigma = 0.03;
    int blocks = 8, visits = 3;
};

RunResults clustered_run(std::size_t cases, double slow, const VisitNoise& noise, std::mt19937& random) {
    std::normal_distribution<double> visit_effect(0.0, noise.tau), block_noise(0.0, noise.sigma);
    RunResults r;
    r.context.anchor = AnchorRecord{.hash = "a", .median_ns = 5e6};
    CaseResult base;
    base.id = base.baseline = "f/base@s", base.source_hash = "b";
    for (int v = 0; v < noise.visits; ++v)
        for (int i = 0; i < noise.blocks; ++i) base.anchor_blocks.push_back(2 * std::exp(block_noise(random))), base.block_visits.push_back(v);
    r.cases.push_back(base);
    for (std::size_t k = 0; k < cases; ++k) {
        CaseResult c;
        c.id = "f/m" + std::to_string(k) + "@s", c.baseline = base.id, c.source_hash = "m";
        for (int v = 0; v < noise.visits; ++v) {
            const double visit = visit_effect(random);
            for (int i = 0; i < noise.blocks; ++i) {
                c.ratio_blocks.push_back((k == 0 ? slow : 1.0) * std::exp(visit + block_noise(random)));
                c.block_visits.push_back(v);
            }
        }
        c.anchor_blocks = c.ratio_blocks;
        r.cases.push_back(c);
    }
    return r;
}

struct GateRate {
    int family = 0, case_by_case = 0, first_slower = 0, any_holds = 0;
};

GateRate gate_rate(int compares, std::size_t cases, double slow, const VisitNoise& noise = {}) {
    std::mt19937 random(7);
    GateRate rate;
    for (int i = 0; i < compares; ++i) {
        const RunResults before = clustered_run(cases, 1.0, noise, random), after = clustered_run(cases, slow, noise, random);
        const RunComparison cmp = compare_runs(before, after, {});
        rate.family += gate_fails(cmp, Gate::family);
        rate.case_by_case += gate_fails(cmp, Gate::case_by_case);
        rate.first_slower += find(cmp, "f/m0@s").verdict == Verdict::slower;
        rate.any_holds += std::ranges::any_of(cmp.common, &BenchmarkComparison::holds);
    }
    return rate;
}

}  // namespace

// Identical builds, 40 cases a compare, visits that disagree (the cells where
// the bootstrap's gate held in about 22% and 50% of compares): a gate at 95%
// per case fails many compares on chance alone; the family gate, whose
// p-values come from the t model over visits, calls a FASTER or SLOWER that
// holds in at most 5% of them (600 compares: its standard error is 0.9%).
TEST(CompareGate, TheFamilyWiseErrorHoldsWhenVisitsDisagree) {
    for (const VisitNoise noise : {VisitNoise{0.02, 0.03, 20}, VisitNoise{0.03, 0.01, 20}}) {
        const GateRate rate = gate_rate(600, 40, 1.0, noise);
        const auto where = ::testing::Message() << "tau " << noise.tau << ", sigma " << noise.sigma << ": " << rate.any_holds
                                                << " of 600 compares held a call; case by case " << rate.case_by_case << " failed";
        ::testing::Test::RecordProperty(fmt::format("held_tau{}_sigma{}", noise.tau, noise.sigma), rate.any_holds);
        EXPECT_LE(rate.any_holds, 30) << where;
        EXPECT_GE(rate.case_by_case, 60) << where << ": the simulated noise is too small to test the correction";
    }
}

// The correction costs power, and visits buy it back: a real 12% slowdown in
// one case of 40, visits 2% apart, fails the gate in 3 of 20 compares at 3
// visits (t with 2 degrees of freedom a run cannot reach alpha / 41) and in
// nearly all at 6.
TEST(CompareGate, ARealSlowdownStillFailsTheFamilyGate) {
    const GateRate rate = gate_rate(20, 40, 1.12, {.visits = 6});
    EXPECT_GE(rate.first_slower, 19) << "of 20 compares";
    EXPECT_GE(rate.family, 18) << "of 20 compares; case by case " << rate.case_by_case;
}

namespace {

// A family baseline made `slower` times slower, its member's time unchanged:
// the member's ratio to the baseline moves by 1 / slower.
RunResults baseline_slowed(double slower, int index) {
    return lt::synthetic_run({.index = index, .member_ratio = 0.8 / slower, .base_anchor = 2 * slower, .base_hash = slower == 1 ? "b" : "b2",
                              .seed = static_cast<unsigned>(index)});
}

HistorySpreads quiet_history() {
    return {.anchor_floor = {{"f/base@s", 0.04}, {"f/member@s", 0.04}}, .time_floor = {}, .machine_threshold = 0.03, .machine_runs = 8};
}

}  // namespace

TEST(CompareBasis, TheHistorysSpreadReplacesTheFixedFloorSoASevenPercentSlowerBaselineIsSlower) {
    const RunResults before = baseline_slowed(1, 1), after = baseline_slowed(1.07, 2);
    const RunComparison cmp = compare_runs(before, after, {.history = quiet_history()});
    EXPECT_EQ(find(cmp, "f/base@s").basis, Basis::sibling);
    EXPECT_EQ(find(cmp, "f/base@s").verdict, Verdict::slower);
    EXPECT_EQ(find(cmp, "f/member@s").basis, Basis::anchor);  // its baseline changed: not on the ratio to it
    EXPECT_EQ(find(cmp, "f/member@s").verdict, Verdict::same);
    EXPECT_TRUE(cmp.machine_event.empty());
    EXPECT_TRUE(gate_fails(cmp, Gate::family));
}

TEST(CompareBasis, AMachineEventBeyondTheHistorysSpreadBecomesNoVerdict) {
    // A CPU-bound process beside the after run: the anchor 1.5 times slower,
    // the member's ratio moved 12% by the machine alone.
    const RunResults before = lt::synthetic_run({.index = 1, .seed = 1});
    const RunResults after = lt::synthetic_run({.index = 2, .anchor_ns = 7.5e6, .member_ratio = 0.9, .seed = 2});
    EXPECT_EQ(find(compare_runs(before, after, {}), "f/member@s").verdict, Verdict::slower);  // what the fixed floor says
    const RunComparison cmp = compare_runs(before, after, {.history = quiet_history()});
    EXPECT_NE(cmp.machine_event.find("machine event: the anchor took x1.500"), std::string::npos) << cmp.machine_event;
    for (const auto& c : cmp.common) {
        EXPECT_NE(c.verdict, Verdict::slower) << c.id;
        EXPECT_NE(c.verdict, Verdict::faster) << c.id;
    }
    EXPECT_EQ(find(cmp, "f/member@s").caveat, cmp.machine_event);
    EXPECT_FALSE(gate_fails(cmp, Gate::case_by_case));
    EXPECT_TRUE(cmp.machine_warning.empty()) << "the history has said it";
}

// With no history of the machine, anchors further apart than the machine
// floor are no event (identical runs drift that far here) but a warning
// beside the verdicts; within the floor, not even that.
TEST(CompareBasis, WithoutAHistoryAnAnchorBeyondTheMachineFloorIsAWarning) {
    const RunResults before = lt::synthetic_run({.index = 1, .seed = 1});
    const RunResults moved = lt::synthetic_run({.index = 2, .anchor_ns = 7.5e6, .member_ratio = 0.9, .seed = 2});
    const RunComparison far = compare_runs(before, moved, {});
    EXPECT_TRUE(far.machine_event.empty());
    EXPECT_NE(far.machine_warning.find("machine: x1.500 is beyond the 10% machine floor, and no history"), std::string::npos)
        << far.machine_warning;
    EXPECT_NE(far.machine_warning.find("--history"), std::string::npos) << far.machine_warning;
    EXPECT_EQ(find(far, "f/member@s").verdict, Verdict::slower) << "the warning changes no verdict";
    EXPECT_TRUE(compare_runs(before, moved, {.machine_floor = 0.6}).machine_warning.empty()) << "x1.5 is within a 60% floor";
    const RunResults drifted = lt::synthetic_run({.index = 2, .anchor_ns = 5.25e6, .member_ratio = 0.9, .seed = 2});
    EXPECT_TRUE(compare_runs(before, drifted, {}).machine_warning.empty());
}

namespace {

// A group of a baseline and `members` members on scene s, 3 visits of 8
// paired blocks. The baseline takes `baseline_cost` (1 before), members 0.8
// to 1.2 of the old baseline; `machine` moves the group's times to the
// anchor (a fixed workload unlike them), not their times to each other.
RunResults sibling_run(double baseline_cost, const std::string& baseline_hash, double machine, unsigned seed) {
    std::mt19937 random(seed);
    std::lognormal_distribution<double> noise(0.0, 0.01);
    RunResults r;
    r.context.anchor = AnchorRecord{.hash = "a", .median_ns = 5e6};
    for (int k = -1; k < 3; ++k) {
        CaseResult c;
        c.id = k < 0 ? "f/base@s" : "f/m" + std::to_string(k) + "@s";
        c.baseline = "f/base@s", c.group = "f@s", c.source_hash = k < 0 ? baseline_hash : "m" + std::to_string(k);
        const double cost = k < 0 ? baseline_cost : 0.8 + 0.2 * k;
        c.ratio = cost / baseline_cost;
        for (int i = 0; i < 24; ++i) {
            if (k >= 0) c.ratio_blocks.push_back(c.ratio * noise(random));
            c.anchor_blocks.push_back(cost * machine * noise(random));
            c.block_visits.push_back(i / 8);
        }
        r.cases.push_back(c);
    }
    return r;
}

}  // namespace

// Issue 27: a family's baseline made 7% slower while the machine moved the
// group's times to the anchor 5%. On the anchor (history floor 4%), its
// members were called FASTER and the baseline missed; each is judged against
// an unchanged member of like cost instead.
TEST(CompareBasis, AChangedBaselineIsJudgedAgainstAnUnchangedMemberAndOnlyItIsCalled) {
    const RunResults before = sibling_run(1.0, "b", 1.0, 1), after = sibling_run(1.07, "b2", 0.95, 2);
    const HistorySpreads history = {.anchor_floor = {{"f/base@s", 0.04}, {"f/m0@s", 0.04}, {"f/m1@s", 0.04}, {"f/m2@s", 0.04}}};
    const RunComparison cmp = compare_runs(before, after, {.history = history});
    const BenchmarkComparison& base = find(cmp, "f/base@s");
    EXPECT_EQ(base.basis, Basis::sibling);
    EXPECT_EQ(base.reference, "f/m1@s");  // ratio 1.0: the member of like cost
    EXPECT_EQ(base.verdict, Verdict::slower);
    EXPECT_NEAR(base.ratio.value, 1.07, 0.01);
    for (const char* id : {"f/m0@s", "f/m1@s", "f/m2@s"}) {
        EXPECT_EQ(find(cmp, id).basis, Basis::sibling) << id;
        EXPECT_EQ(find(cmp, id).verdict, Verdict::same) << id;
        EXPECT_NEAR(find(cmp, id).ratio.value, 1.0, 0.01) << id;
    }
    EXPECT_TRUE(gate_fails(cmp, Gate::family));
}

// A run that found its machine state differing from its history (here its
// ratios, its anchor within its spread): compare names it and calls nothing.
TEST(CompareBasis, ARunWhoseOwnMachineStateDifferedGivesNoVerdict) {
    const RunResults before = lt::synthetic_run({.index = 1, .seed = 1});
    RunResults after = lt::synthetic_run({.index = 2, .member_ratio = 0.9, .seed = 2});
    EXPECT_EQ(find(compare_runs(before, after, {}), "f/member@s").verdict, Verdict::slower);
    after.context.history = {{"machine_state", {{"differs", true}, {"line", "25 of its 124 ratios fell outside"}}}};
    const RunComparison cmp = compare_runs(before, after, {});
    EXPECT_NE(cmp.machine_event.find("the after run's machine state differed from its history (25 of its 124"), std::string::npos)
        << cmp.machine_event;
    for (const auto& c : cmp.common) EXPECT_NE(c.verdict, Verdict::slower) << c.id;
}
