// The findings: the recommended variant of each family, computed from a small
// fixed run (tests/data/findings-run, results.json and stress.json written by
// hand with ratios chosen to exercise each rule) and the shipped catalogue's
// relations.
#include <cmath>
#include <fstream>
#include <random>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include <gtest/gtest.h>

#include "measure/student_t.hpp"
#include "results/recommend.hpp"
#include "results/stress_results.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace fs = std::filesystem;
namespace lt = litbench::testing;

namespace {

const fs::path findings_run = fs::path(LITBENCH_TEST_DATA) / "findings-run";

std::vector<Finding> findings_of(const RecommendInputs& inputs) { return recommend(read_results(findings_run), inputs); }

std::vector<Finding> rows_of(const std::vector<Finding>& findings, const std::string& family) {
    std::vector<Finding> rows;
    for (const Finding& f : findings)
        if (f.family == family) rows.push_back(f);
    return rows;
}

bool says(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

}  // namespace

TEST(Findings, TheFastestAllowedRobustMemberIsRecommendedAndAFasterFragileOneIsPassedOverWithItsReason) {
    const std::vector<StressScore> stress = read_stress_scores(findings_run / "stress.json");
    const auto findings = findings_of({.variants = &lt::catalogue().variants(), .stress = &stress});
    const auto directional = rows_of(findings, "directional");
    ASSERT_EQ(directional.size(), 1u);
    const Finding d = directional.front();
    // separate-point (0.80) is faster but broken at shininess 0 where wmul is robust;
    // separate-directional (0.70) is declared identical but its error is over the tolerance.
    EXPECT_EQ(d.recommended, "directional/branch");
    EXPECT_EQ(d.against, "directional/wmul");
    EXPECT_EQ(d.verdict, "FASTER");
    EXPECT_DOUBLE_EQ(d.ratio, 0.95);
    EXPECT_DOUBLE_EQ(d.floor, CompareSettings{}.effect_floor);
    EXPECT_EQ(d.stress, "robust");
    EXPECT_TRUE(d.scored);
    EXPECT_TRUE(says(d.passed_over, "directional/separate-directional")) << d.passed_over;
    EXPECT_TRUE(says(d.passed_over, "max error")) << d.passed_over;
    EXPECT_TRUE(says(d.passed_over, "and 1 more")) << d.passed_over;
    // Chosen among 3 members: its interval is its blocks' at 1 - 0.05/3, not the file's 95% [0.94, 0.96] (written by hand).
    EXPECT_TRUE(says(finding_line(d), "directional/branch 0.95 [0.914, 0.987] (98.33% CI, corrected for choosing among 3 members) vs "
                                      "directional/wmul FASTER (floor 2%)"))
        << finding_line(d);

    // Without the stress results the broken variant would have been the answer.
    const auto unstressed = findings_of({.variants = &lt::catalogue().variants()});
    EXPECT_EQ(rows_of(unstressed, "directional").front().recommended, "directional/separate-point");
    EXPECT_EQ(rows_of(unstressed, "directional").front().stress, "") << "no stress.json, no stress column";
}

TEST(Findings, TheErrorRuleAndTheStressRuleEachGiveTheirReason) {
    const std::vector<StressScore> stress = read_stress_scores(findings_run / "stress.json");
    // separate-directional's error is what keeps it out: allowed a looser tolerance, it is the answer.
    std::vector<VariantSpec> loose = lt::catalogue().variants();
    for (VariantSpec& v : loose)
        if (v.id == "directional/separate-directional")
            for (Relation& r : v.relations) r.tolerance.max_abs = 1;
    EXPECT_EQ(rows_of(findings_of({.variants = &loose, .stress = &stress}), "directional").front().recommended,
              "directional/separate-directional");
    // Without it in the run, separate-point is the fastest passed over, for its stress verdict.
    RunResults run = read_results(findings_run);
    std::erase_if(run.cases, [](const CaseResult& c) { return c.variant == "directional/separate-directional"; });
    const Finding d = rows_of(recommend(run, {.variants = &lt::catalogue().variants(), .stress = &stress}), "directional").front();
    EXPECT_EQ(d.recommended, "directional/branch");
    EXPECT_EQ(d.passed_over, "directional/separate-point (0.8x) not recommended: broken at shininess-0 where directional/wmul is robust");
}

TEST(Findings, AMustDifferMemberIsNeverTheAnswer) {
    const auto findings = findings_of({.variants = &lt::catalogue().variants()});
    const auto rows = rows_of(findings, "interpolation");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows.front().recommended, "interpolation/perfragment");
    EXPECT_EQ(rows.front().verdict, "-");
    EXPECT_TRUE(says(rows.front().why, "no allowed member is FASTER")) << rows.front().why;
    EXPECT_TRUE(says(rows.front().passed_over, "interpolation/gouraud (0.6x)")) << rows.front().passed_over;
    EXPECT_TRUE(says(rows.front().passed_over, "must_differ")) << rows.front().passed_over;
}

TEST(Findings, OneRowPerStretchOfAxisValuesWithTheSameAnswerInNumericOrder) {
    const auto rows = rows_of(findings_of({.variants = &lt::catalogue().variants()}), "multilight");
    ASSERT_EQ(rows.size(), 2u);
    EXPECT_EQ(rows[0].recommended, "multilight/array") << "ubo at one light is 0.995 [0.965, 1.025]: SAME, no win";
    EXPECT_EQ(rows[0].where, "lightfield, lights=1");
    EXPECT_EQ(rows[1].recommended, "multilight/ubo");
    EXPECT_EQ(rows[1].where, "lightfield, lights=8, 32") << "8 before 32, as numbers";
    EXPECT_EQ(rows[1].groups.size(), 2u);
    EXPECT_DOUBLE_EQ(rows[1].ratio, 0.90) << "the weakest claim of the stretch is shown";
    EXPECT_DOUBLE_EQ(rows[1].ratio_min, 0.85);
    // ssbo-windowed-culled is the largest win but shades with windowed attenuation: nothing relates it to array.
    EXPECT_TRUE(says(rows[1].passed_over, "multilight/ssbo-windowed-culled (0.36x) not recommended: no declared relation to multilight/array"))
        << rows[1].passed_over;
}

TEST(Findings, AnotherBaselineOnRequestAnswersCulledAgainstNotCulled) {
    const auto rows = rows_of(findings_of({.variants = &lt::catalogue().variants(),
                                           .baselines = {{"multilight", "multilight/ssbo-windowed"}}}),
                              "multilight");
    ASSERT_EQ(rows.size(), 3u) << "lights=1 and 8 have no ssbo-windowed: they keep array";
    const Finding culled = rows[2];
    EXPECT_EQ(culled.where, "lightfield, lights=32");
    EXPECT_EQ(culled.against, "multilight/ssbo-windowed");
    EXPECT_EQ(culled.recommended, "multilight/ssbo-windowed-culled");
    // Paired blocks 0.36 (1 + j) over 0.5 (1 + j): the same rounds' noise cancels.
    EXPECT_NEAR(culled.ratio, 0.72, 1e-9);
    EXPECT_NEAR(culled.ratio_low, 0.72, 1e-9);
    EXPECT_EQ(culled.verdict, "FASTER");
    EXPECT_EQ(rows[1].recommended, "multilight/ubo");
}

TEST(Findings, MemberRatioRecoversTheTrueRatioOfTwoNonBaselineMembers) {
    std::mt19937 random(7);
    std::lognormal_distribution<double> round_noise(0.0, 0.05), own_noise(0.0, 0.01);
    CaseResult a, b;
    a.id = "f/a@s", b.id = "f/b@s", a.baseline = b.baseline = "f/base@s";
    for (int i = 0; i < 60; ++i) {
        const double shared = round_noise(random);  // the rounds' machine state, common to both members
        a.ratio_blocks.push_back(0.5 * shared * own_noise(random));
        b.ratio_blocks.push_back(0.8 * shared * own_noise(random));
        a.block_visits.push_back(i / 20), b.block_visits.push_back(i / 20);
    }
    const Ratio r = member_ratio(a, b);
    EXPECT_LT(r.ci.low, 0.625);
    EXPECT_GT(r.ci.high, 0.625);
    EXPECT_LT(r.ci.high - r.ci.low, 0.03) << "pairing cancels the 5% round noise";
    EXPECT_EQ(judge(r, {}), Verdict::faster);
}

TEST(Findings, SurviveResultsJsonAndOlderFilesReadWithout) {
    RunResults run = read_results(findings_run);
    EXPECT_TRUE(run.findings.empty());
    run.findings = recommend(run, {.variants = &lt::catalogue().variants()});
    const fs::path folder = lt::temporary_folder("findings-round-trip");
    write_results(folder, run);
    const RunResults back = read_results(folder);
    ASSERT_EQ(back.findings.size(), run.findings.size());
    for (std::size_t i = 0; i < run.findings.size(); ++i) EXPECT_EQ(finding_line(back.findings[i]), finding_line(run.findings[i]));
    EXPECT_TRUE(read_results(fs::path(LITBENCH_TEST_DATA) / "small-run").findings.empty());
}

// The same answer over two scenes and one axis is one short line of the
// findings table, not a list of every group: it must fit the first screen.
TEST(Findings, TheSameAnswerOverScenesWithTheSameAxisValuesIsOneShortPlace) {
    nlohmann::json j = nlohmann::json::parse(std::ifstream(findings_run / "results.json"));
    nlohmann::json benchmarks = nlohmann::json::array();
    for (const auto& b : j["benchmarks"]) {
        benchmarks.push_back(b);
        if (b["group"] != "interpolation@gouraud/tessellation=8") continue;
        for (const auto& [scene, tessellation] : {std::pair{"gouraud", "16"}, {"perfragment", "8"}, {"perfragment", "16"}}) {
            nlohmann::json copy = b;
            const std::string place = fmt::format("@{}/tessellation={}", scene, tessellation);
            for (const char* key : {"run_name", "name", "baseline", "group"}) {
                std::string text = copy[key];
                text.replace(text.find("@gouraud/tessellation=8"), std::string("@gouraud/tessellation=8").size(), place);
                copy[key] = text;
            }
            copy["scene"] = scene, copy["axes"]["tessellation"] = tessellation;
            benchmarks.push_back(copy);
        }
    }
    j["benchmarks"] = benchmarks;
    const auto rows = rows_of(recommend(from_json(j, "findings-run with four interpolation groups"), {.variants = &lt::catalogue().variants()}),
                              "interpolation");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows.front().where, "gouraud and perfragment, tessellation=8, 16");
    EXPECT_EQ(rows.front().groups.size(), 4u);
}

namespace {

// The findings run, stress results and all, with directional/branch's ratio
// over earlier runs (0.95 [0.94, 0.96] in the run) set as the history would.
Finding directional_with_branch_across(const AcrossRuns& across) {
    const std::vector<StressScore> stress = read_stress_scores(findings_run / "stress.json");
    RunResults run = read_results(findings_run);
    for (CaseResult& c : run.cases)
        if (c.variant == "directional/branch") c.across = across;
    return rows_of(recommend(run, {.variants = &lt::catalogue().variants(), .stress = &stress}), "directional").front();
}

}  // namespace

TEST(Findings, TheIntervalOverRunsIsShownAndTheVerdictUsesItWhereItIsWider) {
    const Finding shown = directional_with_branch_across({.runs = 4, .ratio = 0.95, .low = 0.92, .high = 0.975, .in_machine_state = true});
    EXPECT_EQ(shown.recommended, "directional/branch");
    EXPECT_EQ(shown.verdict, "FASTER");
    EXPECT_EQ(shown.across_runs, 4);
    EXPECT_TRUE(says(finding_line(shown), "over 4 runs 0.95 [0.92, 0.975] (this run's measured in that machine state)")) << finding_line(shown);
    // Its run alone says FASTER; its runs do not: no longer the answer.
    EXPECT_NE(directional_with_branch_across({.runs = 4, .ratio = 0.97, .low = 0.90, .high = 1.04}).recommended, "directional/branch");
    // A narrower interval over runs does not replace the run's own.
    const Finding tight = directional_with_branch_across({.runs = 4, .ratio = 0.95, .low = 0.949, .high = 0.951});
    EXPECT_EQ(tight.recommended, "directional/branch");
    EXPECT_EQ(tight.verdict, "FASTER");
}

// A group whose time never scaled with its work (a cheap case on a fast GPU)
// measured submission: its finding says the variants look alike by construction.
TEST(Findings, ASubmissionBoundGroupSaysItsVariantsLookAlikeByConstruction) {
    RunResults results = read_results(findings_run);
    const auto why_of = [](const std::vector<Finding>& findings, const std::string& family) { return rows_of(findings, family).front().why; };
    const std::string family = results.cases.front().family;
    EXPECT_FALSE(says(why_of(recommend(results, {.variants = &lt::catalogue().variants()}), family), "submission-bound"));
    for (CaseResult& c : results.cases)
        if (c.family == family) c.cpu_bound = true;
    const std::string why = why_of(recommend(results, {.variants = &lt::catalogue().variants()}), family);
    EXPECT_TRUE(says(why, "fixed costs dominate (submission-bound): variants look alike by construction")) << why;
}

// Groups that are every combination of two scenes and two axes read as one
// short place, the axes' values in numeric order.
TEST(Findings, EveryCombinationOfScenesAndTwoAxesIsOneShortPlace) {
    RunResults results;
    for (const char* scene : {"perfragment", "gouraud"})
        for (const char* size : {"1600x1200", "400x300"})
            for (const char* tessellation : {"32", "8"})
                for (const char* variant : {"interpolation/perfragment", "interpolation/gouraud"}) {
                    const std::string place = fmt::format("{}/size={}/tessellation={}", scene, size, tessellation);
                    CaseResult c{.id = std::string(variant) + "@" + place, .variant = variant, .family = "interpolation", .scene = scene,
                                 .group = "interpolation@" + place, .baseline = "interpolation/perfragment@" + place,
                                 .axes = {{"size", size}, {"tessellation", tessellation}}};
                    results.cases.push_back(c);
                }
    const auto rows = rows_of(recommend(results, {.variants = &lt::catalogue().variants()}), "interpolation");
    ASSERT_EQ(rows.size(), 1u);
    EXPECT_EQ(rows.front().where, "gouraud and perfragment, size=400x300, 1600x1200, tessellation=8, 32");
    EXPECT_EQ(rows.front().groups.size(), 8u);
}

namespace {

const fs::path unsure_run = fs::path(LITBENCH_TEST_DATA) / "findings-unsure";

// The fewest visits K' above `visits` with t(K' - 1) x sd / sqrt(K') under `half_width`: the
// t model's half-width at K' visits of a spread `sd` between visits; 0 up to 100 none.
int expected_visits(double half_width, double sd, double confidence, int visits) {
    for (int k = visits + 1; k <= 100; ++k)
        if (student_t_quantile(confidence, k - 1) * sd / std::sqrt(k) < half_width) return k;
    return 0;
}

// The regex between --filter's quotes.
std::regex filter_of(const std::string& command) {
    const std::size_t from = command.find("--filter '") + 10;
    return std::regex(command.substr(from, command.find('\'', from) - from));
}

}  // namespace

// A fixed run (tests/data/findings-unsure, written by hand: two groups over 4
// visits, 3 blocks each, every case 2 s of measuring) whose two members are
// UNSURE. multilight/ubo 0.97, its visits' log medians 3.5% apart (sample
// sd), beyond the floor: settled once its 95% interval excludes 1.
// directional/branch 1.006, 2% apart, within the floor: settled once its 90%
// interval fits inside it. Each finding names the visits, from that spread,
// the measuring they cost and the command that runs them.
TEST(Findings, AnUnsureRowSaysHowManyVisitsWouldSettleItAndHow) {
    const RunResults run = read_results(unsure_run);
    const auto findings = recommend(run, {.variants = &lt::catalogue().variants()});
    const Finding ubo = rows_of(findings, "multilight").at(0);
    EXPECT_EQ(ubo.recommended, "multilight/array");
    EXPECT_EQ(ubo.verdict, "UNSURE");
    EXPECT_EQ(ubo.settle_member, "multilight/ubo");
    const int ubo_visits = expected_visits(-std::log(0.97), 0.035, 0.95, 4);
    ASSERT_GT(ubo_visits, 4);
    EXPECT_EQ(ubo.settle_visits, ubo_visits);
    EXPECT_NEAR(ubo.settle_s, ubo_visits * (2 * 2.0 / 4), 1e-9) << "two members, 0.5 s a visit each";
    EXPECT_TRUE(says(finding_line(ubo), fmt::format("to settle: about {} visits would settle multilight/ubo (this run 4)", ubo_visits)))
        << finding_line(ubo);
    const std::vector<std::string> kept = {fmt::format(" --visits {} ", ubo_visits), "--size '64x48'", "--max-noise 0.08", "--timeout 0.3",
                                           "--axis 'lights=4'", "--force"};
    for (const std::string& part : kept)
        EXPECT_TRUE(says(ubo.settle_command, part)) << part << " in " << ubo.settle_command;
    const std::regex filter = filter_of(ubo.settle_command);
    EXPECT_TRUE(std::regex_search("multilight/array@lightfield/lights=4", filter)) << ubo.settle_command;
    EXPECT_TRUE(std::regex_search("multilight/ubo@lightfield/lights=4", filter)) << ubo.settle_command;
    EXPECT_FALSE(std::regex_search("multilight/ubo@lightfield/lights=40", filter)) << ubo.settle_command;
    EXPECT_FALSE(std::regex_search("directional/branch@directional", filter)) << ubo.settle_command;

    const Finding branch = rows_of(findings, "directional").at(0);
    EXPECT_EQ(branch.verdict, "UNSURE");
    const double to_the_floor = std::min(std::log(1.02) - std::log(1.006), std::log(1.006) - std::log(0.98));
    const int branch_visits = expected_visits(to_the_floor, 0.02, 0.90, 4);
    ASSERT_GT(branch_visits, 4);
    EXPECT_EQ(branch.settle_visits, branch_visits);

    // What would settle it survives results.json.
    RunResults written = run;
    written.findings = findings;
    const fs::path folder = lt::temporary_folder("findings-unsure");
    write_results(folder, written);
    const Finding back = rows_of(read_results(folder).findings, "multilight").at(0);
    EXPECT_EQ(back.settle_visits, ubo_visits);
    EXPECT_EQ(back.settle_command, ubo.settle_command);
    EXPECT_EQ(finding_line(back), finding_line(ubo));
}

// The settle command runs as printed: against a run of a data folder of its
// own with an extra variants folder, on a chosen device, with the family's
// findings taken against --baseline, it names them all, and `litbench` parses
// it and lists exactly the cases it would measure.
TEST(Findings, TheSettleCommandRunsAsPrintedWithTheRunsDataAndBaseline) {
    const fs::path data = lt::temporary_folder("settle-data");
    for (const char* part : {"shaders", "variants"})
        fs::copy(fs::path(LITBENCH_DATA_DIR) / part, data / part, fs::copy_options::recursive);
    RunResults run = read_results(unsure_run);
    const fs::path more = lt::temporary_folder("settle-more-variants");
    run.context.settings->data = data.string();
    run.context.settings->variant_folders = {more.string()};
    run.context.settings->device = "0";
    const auto findings = recommend(run, {.variants = &lt::catalogue().variants(), .baselines = {{"directional", "directional/branch"}}});
    const Finding branch = rows_of(findings, "directional").at(0);
    ASSERT_EQ(branch.verdict, "UNSURE");
    const std::string& command = branch.settle_command;
    ASSERT_TRUE(command.starts_with("litbench --data '" + data.string() + "' --variants")) << command;
    for (const std::string& part : {" --variants '" + more.string() + "'", std::string(" --device '0' run "), std::string(" --baseline 'directional/branch'")})
        EXPECT_TRUE(says(command, part)) << part << " in " << command;
    EXPECT_FALSE(says(rows_of(findings, "multilight").at(0).settle_command, "--baseline")) << "only the family that chose one";

    const lt::CommandResult listed = lt::run_litbench(command.substr(std::string("litbench ").size()) + " --list");
    ASSERT_EQ(listed.exit_code, 0) << command << "\n" << listed.output;
    std::set<std::string> ids;
    std::istringstream lines(listed.output);
    for (std::string line; std::getline(lines, line);)
        if (line.find(' ') == std::string::npos) ids.insert(line);  // the ids; the count line has spaces
    EXPECT_EQ(ids, (std::set<std::string>{"directional/branch@directional", "directional/wmul@directional"})) << listed.output;
}
