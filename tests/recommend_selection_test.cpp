// Recommendations that correct for their pick (issue 29): the fastest of
// several FASTER members, each judged on its own 95% interval, is biased
// toward looking faster than it is, so recommend() judges a group's m members
// at 1 - 0.05/m each (Bonferroni) and shows the picked one's interval at that
// confidence. Groups built by hand: a baseline and members whose paired
// blocks are simulated or fixed, as a run's group_results.cpp fills them.
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <gtest/gtest.h>

#include "measure/student_t.hpp"
#include "results/recommend.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

// One group's cases: the baseline "f/base@s" and a member per entry of
// `blocks`, "f/m1@s" on, each with its paired blocks split over visits by
// `visit_of` and its ratio and 95% interval from them as a run computes them.
RunResults group_of(const std::vector<std::vector<double>>& blocks, const std::vector<int>& visit_of) {
    RunResults run;
    const auto member = [&](const std::string& variant) {
        return CaseResult{.id = variant + "@s", .variant = variant, .family = "f", .scene = "s", .group = "f@s", .baseline = "f/base@s"};
    };
    run.cases.push_back(member("f/base"));
    for (std::size_t i = 0; i < blocks.size(); ++i) {
        CaseResult c = member(fmt::format("f/m{}", i + 1));
        c.ratio_blocks = blocks[i], c.block_visits = visit_of;
        const Estimate e = clustered_median(split_by_cluster(c.ratio_blocks, c.block_visits));
        c.ratio = e.value, c.ratio_low = e.ci.low, c.ratio_high = e.ci.high, c.ratio_log_se = e.log_se, c.ratio_df = e.df;
        c.visits = static_cast<int>(split_by_cluster(c.ratio_blocks, c.block_visits).size());
        run.cases.push_back(c);
    }
    return run;
}

// Every member declared identical to the baseline: only their times decide.
std::vector<VariantSpec> members_identical_to_base(std::size_t members) {
    std::vector<VariantSpec> variants{{.id = "f/base", .family = "f"}};
    for (std::size_t i = 1; i <= members; ++i)
        variants.push_back({.id = fmt::format("f/m{}", i), .family = "f", .relations = {{.kind = RelationKind::identical, .other = "f/base"}}});
    return variants;
}

Finding only_finding(const RunResults& run, const std::vector<VariantSpec>& variants) {
    const std::vector<Finding> findings = recommend(run, {.variants = &variants});
    EXPECT_EQ(findings.size(), 1u);
    return findings.front();
}

bool covers(double low, double high, double truth) { return low <= truth && truth <= high; }
bool says(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

constexpr std::size_t simulated_members = 4;
constexpr double true_ratio = 0.97;  // every member 3% faster than the baseline: FASTER at the 2% floor, and none faster than another
constexpr int visits = 8, blocks_per_visit = 2;
constexpr double visit_sigma = 0.008, block_sigma = 0.003;  // log-normal: a visit's layout, then each block's rounds

// `simulated_members` members' blocks: a visit-level offset drawn per member
// and visit, then block noise; independent between members, the case where
// the fastest estimate is most often a lucky draw.
std::vector<std::vector<double>> simulated_blocks(std::mt19937& random) {
    std::normal_distribution<double> visit_noise(0.0, visit_sigma), block_noise(0.0, block_sigma);
    std::vector<std::vector<double>> blocks(simulated_members);
    for (auto& member : blocks)
        for (int v = 0; v < visits; ++v) {
            const double offset = visit_noise(random);
            for (int b = 0; b < blocks_per_visit; ++b) member.push_back(true_ratio * std::exp(offset + block_noise(random)));
        }
    return blocks;
}

std::vector<int> simulated_visits() {
    std::vector<int> visit_of;
    for (int v = 0; v < visits; ++v) visit_of.insert(visit_of.end(), blocks_per_visit, v);
    return visit_of;
}

// The rule before the correction: the fastest member FASTER on its own 95% interval, or none.
const CaseResult* fastest_faster_alone(const RunResults& run) {
    const CaseResult* fastest = nullptr;
    for (const CaseResult& c : run.cases)
        if (c.id != c.baseline && judge({c.ratio, {c.ratio_low, c.ratio_high}}, {}) == Verdict::faster && (!fastest || c.ratio < fastest->ratio))
            fastest = &c;
    return fastest;
}

}  // namespace

// Many groups of 4 equally fast members: the recommended member's corrected
// interval covers its true ratio in at least 95% of them (93%: 400 groups
// leave about 1.1% of simulation error), while the fastest member's own 95%
// interval, the one shown before, covers it less often: picking the lowest of
// four estimates picks the ones that came out low.
TEST(RecommendSelection, ThePickedMembersCorrectedIntervalCoversItsTrueRatio) {
    constexpr int groups = 400;
    const std::vector<VariantSpec> variants = members_identical_to_base(simulated_members);
    std::mt19937 random(29);
    int recommended = 0, corrected_covers = 0, picked_alone = 0, alone_covers = 0;
    for (int g = 0; g < groups; ++g) {
        const RunResults run = group_of(simulated_blocks(random), simulated_visits());
        const Finding f = only_finding(run, variants);
        if (f.recommended != "f/base") {
            ++recommended;
            corrected_covers += covers(f.ratio_low, f.ratio_high, true_ratio);
            EXPECT_EQ(f.chosen_among, 4);
            EXPECT_DOUBLE_EQ(f.confidence, 1 - 0.05 / 4);
        }
        if (const CaseResult* alone = fastest_faster_alone(run)) {
            ++picked_alone;
            alone_covers += covers(alone->ratio_low, alone->ratio_high, true_ratio);
        }
    }
    EXPECT_GE(recommended, 0.9 * groups) << "a 3% win over a 2% floor is found in most groups";
    EXPECT_GE(corrected_covers, 0.93 * recommended) << corrected_covers << " of " << recommended;
    EXPECT_LT(alone_covers, 0.93 * picked_alone) << "the uncorrected pick: " << alone_covers << " of " << picked_alone;
}

namespace {

// f/m1's blocks in one visit: median 0.95; its 95% interval [x(2), x(9)] =
// [0.94, 0.97] excludes 1, its 98.75% one [x(1), x(10)] = [0.93, 1.01] does not.
const std::vector<double> faster_alone_blocks = {0.93, 0.94, 0.945, 0.95, 0.95, 0.95, 0.96, 0.965, 0.97, 1.01};
const std::vector<double> same_blocks = {0.996, 0.997, 0.998, 0.999, 1.0, 1.0, 1.001, 1.002, 1.003, 1.004};
const std::vector<int> one_visit(10, 0);

}  // namespace

// A member FASTER on its own 95% interval but not on the one corrected for
// choosing among 4 is not recommended, and the finding says why; alone in its
// group (m = 1) the same member is, on its plain 95% interval.
TEST(RecommendSelection, AMemberFasterOnlyBeforeTheCorrectionIsNotRecommended) {
    const RunResults four = group_of({faster_alone_blocks, same_blocks, same_blocks, same_blocks}, one_visit);
    ASSERT_EQ(judge({four.cases[1].ratio, {four.cases[1].ratio_low, four.cases[1].ratio_high}}, {}), Verdict::faster);
    const Finding f = only_finding(four, members_identical_to_base(4));
    EXPECT_EQ(f.recommended, "f/base");
    EXPECT_EQ(f.chosen_among, 4);
    EXPECT_DOUBLE_EQ(f.confidence, 0.9875);
    EXPECT_TRUE(says(f.why, "no allowed member is FASTER than f/base")) << f.why;
    EXPECT_TRUE(says(f.why, "f/m1 (0.95x) not recommended: FASTER on its own 95% interval, not at the 98.75% each that choosing among "
                            "4 members needs"))
        << f.why;

    // The corrected confidence survives results.json.
    RunResults written = four;
    written.findings = {f};
    const auto folder = lt::temporary_folder("recommend-selection");
    write_results(folder, written);
    const Finding back = read_results(folder).findings.at(0);
    EXPECT_EQ(back.chosen_among, 4);
    EXPECT_DOUBLE_EQ(back.confidence, 0.9875);

    const RunResults alone = group_of({faster_alone_blocks}, one_visit);
    const Finding a = only_finding(alone, members_identical_to_base(1));
    EXPECT_EQ(a.recommended, "f/m1");
    EXPECT_EQ(a.verdict, "FASTER");
    EXPECT_DOUBLE_EQ(a.ratio_low, 0.94);
    EXPECT_DOUBLE_EQ(a.ratio_high, 0.97);
    EXPECT_EQ(a.chosen_among, 1);
    EXPECT_FALSE(says(finding_line(a), "corrected")) << finding_line(a);
}

// Recommended among several, the member's shown interval is the corrected
// one and every place that prints it says so.
TEST(RecommendSelection, ARecommendedMembersIntervalSaysItIsCorrected) {
    std::vector<double> clear_win = faster_alone_blocks;
    clear_win.back() = 0.975;  // now [x(1), x(10)] = [0.93, 0.975] excludes 1 too
    const Finding f = only_finding(group_of({clear_win, same_blocks, same_blocks, same_blocks}, one_visit), members_identical_to_base(4));
    EXPECT_EQ(f.recommended, "f/m1");
    EXPECT_EQ(f.verdict, "FASTER");
    EXPECT_DOUBLE_EQ(f.ratio_low, 0.93) << "the 98.75% interval, not the run's 95% one [0.94, 0.97]";
    EXPECT_DOUBLE_EQ(f.ratio_high, 0.975);
    EXPECT_TRUE(says(f.why, "interval corrected for choosing among 4 members (98.75% each)")) << f.why;
    EXPECT_TRUE(says(finding_line(f), "f/m1 0.95 [0.93, 0.975] (98.75% CI, corrected for choosing among 4 members) vs f/base FASTER"))
        << finding_line(f);
}

namespace {

// Blocks of one member: per visit three blocks about `ratio` x exp(offset),
// so that visit's median is exactly that and the visits' log medians spread
// as `visit_offsets` do.
std::vector<double> visit_blocks(double ratio, const std::vector<double>& visit_offsets, double scale = 1) {
    std::vector<double> blocks;
    for (const double offset : visit_offsets)
        for (const double within : {0.999, 1.0, 1.001}) blocks.push_back(ratio * std::exp(scale * offset) * within);
    return blocks;
}

std::vector<int> three_blocks_a_visit(std::size_t visits) {
    std::vector<int> visit_of;
    for (std::size_t v = 0; v < visits; ++v) visit_of.insert(visit_of.end(), 3, static_cast<int>(v));
    return visit_of;
}

const std::vector<double> eight_offsets = {-0.004, 0.004, -0.002, 0.002, 0, 0.003, -0.003, 0.001};

// The t interval at `confidence` on the log medians ratio x exp(scale x offset), computed here from the definition.
Interval expected_interval(double ratio, const std::vector<double>& offsets, double scale, double confidence) {
    std::vector<double> logs;
    for (const double o : offsets) logs.push_back(std::log(ratio) + scale * o);
    const double k = static_cast<double>(logs.size());
    double mean = 0, squares = 0;
    for (const double x : logs) mean += x / k;
    for (const double x : logs) squares += (x - mean) * (x - mean);
    const double half = student_t_quantile(confidence, k - 1) * std::sqrt(squares / (k - 1)) / std::sqrt(k);
    return {std::exp(mean - half), std::exp(mean + half)};
}

}  // namespace

// Three members within half a per cent of the baseline over 8 visits: each
// one's equivalence interval at 1 - 0.10/3 (the two one-sided tests corrected
// for 3 members) is inside the 2% floor. The finding says SAME, names them
// and shows the widest of those intervals, f/m3's (its visits spread twice as far).
TEST(RecommendSelection, MembersAllEquivalentToTheBaselineAreASameFindingWithItsWidestInterval) {
    const RunResults run = group_of({visit_blocks(0.995, eight_offsets), visit_blocks(1.0, eight_offsets), visit_blocks(1.004, eight_offsets, 2)},
                                    three_blocks_a_visit(8));
    const Finding f = only_finding(run, members_identical_to_base(3));
    EXPECT_EQ(f.recommended, "f/base");
    EXPECT_EQ(f.verdict, "SAME");
    EXPECT_EQ(f.same_as, (std::vector<std::string>{"f/m1", "f/m2", "f/m3"}));
    const Interval widest = expected_interval(1.004, eight_offsets, 2, 1 - 0.10 / 3);
    EXPECT_EQ(f.same_widest, "f/m3");
    EXPECT_NEAR(f.same_low, widest.low, 1e-12);
    EXPECT_NEAR(f.same_high, widest.high, 1e-12);
    EXPECT_DOUBLE_EQ(f.same_confidence, 1 - 0.10 / 3);
    EXPECT_TRUE(f.differing.empty()) << f.differing;
    EXPECT_TRUE(says(finding_line(f), "f/base SAME within ±2%: these 4 ways cost the same here (f/base, f/m1, f/m2, f/m3); widest f/m3 1"))
        << finding_line(f);
    EXPECT_TRUE(says(finding_line(f), "(96.67% CI of the equivalence test, corrected for 3 members)")) << finding_line(f);
}

// Where one member's visits spread too far to call it SAME or FASTER, the
// finding says both: the two that are SAME, and the one that is UNSURE.
TEST(RecommendSelection, SomeSameAndOneUnsureSaysBoth) {
    const RunResults run = group_of({visit_blocks(0.995, eight_offsets), visit_blocks(1.0, eight_offsets), visit_blocks(1.004, eight_offsets, 8)},
                                    three_blocks_a_visit(8));
    const Finding f = only_finding(run, members_identical_to_base(3));
    EXPECT_EQ(f.recommended, "f/base");
    EXPECT_EQ(f.verdict, "UNSURE");
    EXPECT_EQ(f.same_as, (std::vector<std::string>{"f/m1", "f/m2"}));
    EXPECT_TRUE(says(f.differing, "f/m3 UNSURE")) << f.differing;
    EXPECT_EQ(f.settle_member, "f/m3");
    EXPECT_TRUE(says(finding_line(f), "these 3 ways cost the same here (f/base, f/m1, f/m2)")) << finding_line(f);
}

// A ratio judged on its interval over runs (wider than this run's) can be
// SAME: that interval is the history's 95% prediction interval,
// t(runs - 1) x s x sqrt(1 + 1/runs), so its equivalence interval is the same
// spread at 90% with runs - 1 degrees of freedom.
TEST(RecommendSelection, ARatioJudgedOverRunsCanBeSame) {
    RunResults run = group_of({visit_blocks(1.001, eight_offsets, 0.1)}, three_blocks_a_visit(8));
    run.cases[1].across = {.runs = 8, .ratio = 1.0, .low = 0.985, .high = 1.015};
    const Finding f = only_finding(run, members_identical_to_base(1));
    EXPECT_EQ(f.verdict, "SAME");
    EXPECT_EQ(f.same_as, (std::vector<std::string>{"f/m1"}));
    const double half_90 = student_t_quantile(0.90, 7) * std::log(1.015 / 0.985) / 2 / student_t_quantile(0.95, 7);
    EXPECT_NEAR(f.same_low, std::exp(-half_90), 1e-12);
    EXPECT_NEAR(f.same_high, std::exp(half_90), 1e-12);
}

// FASTER by less than twice the floor is marked as near it; by more, not.
TEST(RecommendSelection, AFindingWithinTwiceTheFloorIsMarkedNearIt) {
    const std::vector<double> offsets = {-0.001, 0.001, -0.001, 0.001};
    const Finding near = only_finding(group_of({visit_blocks(0.962, offsets)}, three_blocks_a_visit(4)), members_identical_to_base(1));
    EXPECT_EQ(near.verdict, "FASTER");
    EXPECT_TRUE(near.near_floor);
    EXPECT_TRUE(says(finding_line(near), "(near the 2% floor: a rerun may change it)")) << finding_line(near);
    const Finding clear = only_finding(group_of({visit_blocks(0.958, offsets)}, three_blocks_a_visit(4)), members_identical_to_base(1));
    EXPECT_EQ(clear.verdict, "FASTER");
    EXPECT_FALSE(clear.near_floor);
    EXPECT_FALSE(says(finding_line(clear), "near the")) << finding_line(clear);
}

// 0.9801 sits on the 2% floor: its equivalence interval would have to shrink
// to a hundredth of a per cent to fit inside it, which no number of visits up
// to run's 100 gives at this spread. The finding says so and offers no command.
TEST(RecommendSelection, AnUnsureRatioOnTheFloorIsTooCloseToSettleByVisits) {
    const std::vector<double> offsets = {-0.00866, 0.00866, -0.00866, 0.00866};  // sample sd 1%
    const Finding f = only_finding(group_of({visit_blocks(0.9801, offsets)}, three_blocks_a_visit(4)), members_identical_to_base(1));
    EXPECT_EQ(f.verdict, "UNSURE");
    EXPECT_EQ(f.settle_visits, 0);
    EXPECT_TRUE(f.settle_command.empty()) << f.settle_command;
    EXPECT_TRUE(says(f.settle, "f/m1 is too close to the 2% floor to settle by visits at its spread over visits (1%): 100 would not")) << f.settle;
}
