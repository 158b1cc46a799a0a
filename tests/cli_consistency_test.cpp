// The subcommands agree with each other: an empty selection is a usage error
// everywhere, --family selects in run, check and stress as in list, a typo
// gets a "did you mean", list fits a terminal, and compare refuses runs set
// up differently unless told otherwise.
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compare/catalogue_check.hpp"
#include "stress/stress_suite.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;
namespace fs = std::filesystem;
using namespace litbench;

namespace {

bool says(const lt::CommandResult& r, const std::string& part) { return r.output.find(part) != std::string::npos; }

fs::path copy_of_small_run(const std::string& name) {
    const fs::path folder = lt::temporary_folder(name) / "small-run";
    fs::copy(fs::path(LITBENCH_TEST_DATA) / "small-run", folder, fs::copy_options::recursive);
    return folder;
}

}  // namespace

TEST(Cli, CheckWithAFilterThatMatchesNothingExitsTwoLikeRunAndStress) {
    const auto check = lt::run_litbench("check --filter '^no-such-variant$'");
    EXPECT_EQ(check.exit_code, 2) << check.output;
    EXPECT_TRUE(says(check, "no variant matches --filter and --family")) << check.output;
    const auto run = lt::run_litbench("run --filter '^no-such-variant$' --list");
    EXPECT_EQ(run.exit_code, 0) << "--list of nothing lists nothing\n" << run.output;
}

TEST(Cli, FamilySelectsInRunCheckAndStressAsInList) {
    const auto listed = lt::run_litbench("run --family spot --list");
    ASSERT_EQ(listed.exit_code, 0) << listed.output;
    std::istringstream lines(listed.output);
    int cases = 0;
    for (std::string line; std::getline(lines, line);)
        if (line.find('@') != std::string::npos && line.find(' ') == std::string::npos) {
            EXPECT_TRUE(line.starts_with("spot/")) << line;
            ++cases;
        }
    EXPECT_GT(cases, 0) << listed.output;
    for (const VariantSpec* v : checked_variants(lt::catalogue(), {.family = "spot"})) EXPECT_EQ(v->family, "spot") << v->id;
    EXPECT_FALSE(checked_variants(lt::catalogue(), {.family = "spot"}).empty());
    const auto plan = stress_plan(lt::catalogue(), load_stress_cases(lt::data(), lt::catalogue()), {.family = "toon"});
    ASSERT_FALSE(plan.empty());
    for (const auto& entry : plan)
        for (const VariantSpec* v : entry.variants) EXPECT_EQ(v->family, "toon") << v->id;
    for (const char* command : {"run --list", "check", "stress", "list"}) {
        const auto typo = lt::run_litbench(std::string(command) + " --family spto");
        EXPECT_EQ(typo.exit_code, 2) << command << "\n" << typo.output;
        EXPECT_TRUE(says(typo, "unknown family 'spto'; did you mean 'spot'?")) << command << "\n" << typo.output;
    }
}

TEST(Cli, RunResumeWithoutOutIsAnError) {
    const auto r = lt::run_litbench("run --resume --filter '^spot/cos@'");
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_TRUE(says(r, "--resume needs --out")) << r.output;
}

TEST(Cli, ATypoInASubcommandAnOptionOrAVariantIdGetsADidYouMean) {
    const auto subcommand = lt::run_litbench("rnu --list");
    EXPECT_EQ(subcommand.exit_code, 2) << subcommand.output;
    EXPECT_TRUE(says(subcommand, "rnu: did you mean 'run'?")) << subcommand.output;
    const auto option = lt::run_litbench("run --filtr spot --list");
    EXPECT_EQ(option.exit_code, 2) << option.output;
    EXPECT_TRUE(says(option, "--filtr: did you mean '--filter'?")) << option.output;
    const auto variant = lt::run_litbench("chart --baseline spot/coss " + copy_of_small_run("typo").string());
    EXPECT_EQ(variant.exit_code, 2) << variant.output;
    EXPECT_TRUE(says(variant, "unknown variant 'spot/coss'; did you mean 'spot/cos'?")) << variant.output;
}

TEST(Cli, ListFitsAHundredColumnsWithDescriptionAndBaseline) {
    const auto all = lt::run_litbench("list");
    ASSERT_EQ(all.exit_code, 0) << all.output;
    std::istringstream lines(all.output);
    std::string header;
    std::getline(lines, header);
    EXPECT_TRUE(header.starts_with("variant")) << header;
    EXPECT_NE(header.find("baseline"), std::string::npos) << header;
    EXPECT_NE(header.find("description"), std::string::npos) << header;
    for (std::string line; std::getline(lines, line);) EXPECT_LE(line.size(), 100u) << line;
    EXPECT_TRUE(says(all, "directional/wmul")) << all.output;
    EXPECT_TRUE(says(all, lt::catalogue().variant("directional/wmul").description.substr(0, 20))) << all.output;
    const auto one = lt::run_litbench("list --family spot");
    ASSERT_EQ(one.exit_code, 0) << one.output;
    EXPECT_TRUE(says(one, "variants in family spot")) << one.output;
    EXPECT_FALSE(says(one, "families")) << one.output;
}

TEST(Cli, ImagesTakesAnOptionalFolderInEverySubcommandDefaultingBesideTheResults) {
    const fs::path folder = lt::temporary_folder("images-everywhere");
    const auto check = lt::run_shell("cd " + folder.string() + " && " + LITBENCH_EXE +
                                     " check --filter '^spot/cos$' --size 32x24 --images 2>&1");
    ASSERT_EQ(check.exit_code, 0) << check.output;
    EXPECT_TRUE(fs::exists(folder / "results/check/images/spot_cos@spot.png")) << check.output;
    const auto into = lt::run_litbench("check --filter '^spot/cos$' --size 32x24 --images " + (folder / "mine").string());
    ASSERT_EQ(into.exit_code, 0) << into.output;
    EXPECT_TRUE(fs::exists(folder / "mine/spot_cos@spot.png")) << into.output;
    const auto stress = lt::run_litbench("stress --cases '^toon-facing-light$' --filter '^toon/lecture$' --out " + (folder / "stress").string() +
                                         " --images");
    ASSERT_EQ(stress.exit_code, 0) << stress.output;
    EXPECT_TRUE(fs::exists(folder / "stress/images/toon_lecture@toon-facing-light.png")) << stress.output;
    for (const char* command : {"run", "check", "stress"}) {
        const auto help = lt::run_litbench(std::string(command) + " --help");
        EXPECT_TRUE(says(help, "--images [DIR]")) << command << "\n" << help.output;
    }
}

TEST(Cli, CompareRefusesRunsSetUpDifferentlyUnlessAllowedAndCountsTheUnshared) {
    const fs::path before = copy_of_small_run("compare-before");
    const fs::path after = copy_of_small_run("compare-after");
    nlohmann::json j = nlohmann::json::parse(std::ifstream(after / "results.json"));
    j["context"]["size"] = "800x600";
    j["context"]["settings"]["max_noise"] = 0.02;
    nlohmann::json kept = nlohmann::json::array();
    for (const auto& e : j["benchmarks"])
        if (!e["run_name"].get<std::string>().starts_with("multilight/")) kept.push_back(e);
    j["benchmarks"] = kept;
    std::ofstream(after / "results.json") << j.dump();

    const auto refused = lt::run_litbench("compare " + before.string() + " " + after.string());
    EXPECT_EQ(refused.exit_code, 2) << refused.output;
    EXPECT_TRUE(says(refused, "size (64x48 before, 800x600 after)")) << refused.output;
    EXPECT_TRUE(says(refused, "setting max_noise (0.08 before, 0.02 after)")) << refused.output;
    EXPECT_TRUE(says(refused, "--allow-different")) << refused.output;

    const auto allowed = lt::run_litbench("compare --allow-different " + before.string() + " " + after.string());
    EXPECT_EQ(allowed.exit_code, 0) << allowed.output;
    EXPECT_TRUE(says(allowed, "allowed difference: size (64x48 before, 800x600 after)")) << allowed.output;
    EXPECT_TRUE(says(allowed, "8 benchmarks only in " + before.string())) << allowed.output;
    EXPECT_FALSE(says(allowed, "only in " + before.string() + ": ")) << "one line, not one per benchmark\n" << allowed.output;
}
