// `litbench history` and the history of `run`, end to end: real results
// folders imported into a real SQLite file, read back as the user reads them.
#include <cmath>
#include <fstream>

#include <fmt/core.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "results/run_results.hpp"
#include "synthetic_run.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

// Eight runs of one build but the member, which carries 5% more work from the
// fourth run on; the sixth run had a CPU-bound process beside it (the anchor
// 1.5 times slower, the member's ratio and the baseline's anchor-normalised
// time moved by the machine).
std::vector<fs::path> stepped_runs(const fs::path& root) {
    std::vector<fs::path> folders;
    for (int i = 0; i < 8; ++i) {
        const double jitter = 1 + 0.003 * std::sin(3.0 * i), loaded = i == 5 ? 1.5 : 1.0;
        lt::SyntheticRun s{.index = i, .anchor_ns = 5e6 * loaded * jitter, .member_ratio = 0.8 * jitter * (i >= 3 ? 1.05 : 1.0),
                           .base_anchor = 2 / jitter, .member_hash = i >= 3 ? "m2" : "m"};
        if (i == 5) s.member_ratio *= 0.8, s.base_anchor *= 0.75;
        folders.push_back(root / fmt::format("run{}", i));
        write_results(folders.back(), lt::synthetic_run(s));
    }
    return folders;
}

std::string joined(const std::vector<fs::path>& folders) {
    std::string out;
    for (const auto& f : folders) out += " " + f.string();
    return out;
}

}  // namespace

TEST(HistoryCommand, ImportListShowAndChangesFindTheStepAndTheMachineEvent) {
    const fs::path root = lt::temporary_folder("history-command");
    const std::string history = " --history " + (root / "h.sqlite").string();
    const std::vector<fs::path> runs = stepped_runs(root);
    const auto imported = lt::run_litbench("history import" + joined(runs) + history);
    ASSERT_EQ(imported.exit_code, 0) << imported.output;
    EXPECT_NE(imported.output.find("8 of 8 runs added"), std::string::npos) << imported.output;
    EXPECT_NE(lt::run_litbench("history import " + runs[0].string() + history).output.find("already in the history"), std::string::npos);

    const auto list = lt::run_litbench("history list --json" + history);
    ASSERT_EQ(list.exit_code, 0) << list.output;
    EXPECT_EQ(nlohmann::json::parse(list.output).size(), 8u);
    const auto show = lt::run_litbench("history show f/member@s --json" + history);
    ASSERT_EQ(show.exit_code, 0) << show.output;
    EXPECT_EQ(nlohmann::json::parse(show.output)[0]["points"].size(), 8u);

    const auto changes = lt::run_litbench("history changes --json" + history);
    ASSERT_EQ(changes.exit_code, 0) << changes.output;
    const nlohmann::json j = nlohmann::json::parse(changes.output);
    ASSERT_FALSE(j["changes"].empty()) << j.dump(1);
    for (const auto& c : j["changes"]) {
        EXPECT_FALSE(c["machine_event"]) << c.dump();
        EXPECT_EQ(c["case"], "f/member@s") << c.dump();
        EXPECT_EQ(c["run"], 4) << c.dump();  // the fourth stored run
        EXPECT_EQ(c["cause"], "its source changed");
        EXPECT_NEAR(c["size"].get<double>(), 0.05, 0.01);
    }
    const nlohmann::json events = j["machine_events"].begin().value();
    ASSERT_EQ(events.size(), 1u) << events.dump(1);
    EXPECT_EQ(events[0]["run"], 6);
    EXPECT_NEAR(events[0]["deviation"].get<double>(), 0.5, 0.02);
}

TEST(HistoryCommand, CompareNamesTheMachineEventTheHistoryShowsAndCallsNothing) {
    const fs::path root = lt::temporary_folder("history-compare");
    const std::string history = " --history " + (root / "h.sqlite").string();
    const std::vector<fs::path> runs = stepped_runs(root);
    ASSERT_EQ(lt::run_litbench("history import" + joined(runs) + history).exit_code, 0);
    const auto loaded = lt::run_litbench("compare " + runs[4].string() + " " + runs[5].string() + history);
    EXPECT_EQ(loaded.exit_code, 0) << loaded.output;
    EXPECT_NE(loaded.output.find("machine event: the anchor took x1.5"), std::string::npos) << loaded.output;
    EXPECT_NE(loaded.output.find("gate: no case called faster or slower"), std::string::npos) << loaded.output;
    const auto quiet = lt::run_litbench("compare " + runs[3].string() + " " + runs[4].string() + history);
    EXPECT_EQ(quiet.output.find("machine event"), std::string::npos) << quiet.output;
    EXPECT_NE(quiet.output.find("floors: from the history's between-run spread for 2 cases"), std::string::npos) << quiet.output;
}

TEST(HistoryCommand, ReadingAHistoryThatIsNotThereIsAnInputError) {
    const auto r = lt::run_litbench("history list --history " + (lt::temporary_folder("history-none") / "none.sqlite").string());
    EXPECT_EQ(r.exit_code, 2);
    EXPECT_NE(r.output.find("none.sqlite: no history there"), std::string::npos) << r.output;
}

namespace {

const std::string tiny_run = "run --filter '^spot/cos@' --size 32x24 --cpu-min-time 0.01 --timeout 0.2 --min-samples 6 --no-chart "
                             "--no-reference --cache '' --quiet";

}  // namespace

TEST(HistoryCommand, ARunRemembersItselfAndReadsItsEarlierRuns) {
    const fs::path root = lt::temporary_folder("history-run");
    const std::string history = " --history " + (root / "h.sqlite").string();
    for (const char* name : {"a", "b"}) {
        const auto r = lt::run_litbench(tiny_run + " --out " + (root / name).string() + history);
        ASSERT_EQ(r.exit_code, 0) << r.output;
    }
    const RunResults second = read_results(root / "b");
    EXPECT_EQ(second.context.history["earlier_runs"], 1);
    EXPECT_EQ(second.context.history["trends"]["families"][0]["cases"][0]["points"].size(), 2u);
    const auto off = lt::run_litbench(tiny_run + " --out " + (root / "c").string() + " --history ''");
    ASSERT_EQ(off.exit_code, 0) << off.output;
    EXPECT_TRUE(read_results(root / "c").context.history.is_null());
}

TEST(HistoryCommand, ADamagedHistoryIsNamedAndTheRunsResultsAreStillWritten) {
    const fs::path root = lt::temporary_folder("history-damaged-run");
    std::ofstream(root / "h.sqlite") << std::string(8192, 'x');
    const auto r = lt::run_litbench(tiny_run + " --out " + (root / "a").string() + " --history " + (root / "h.sqlite").string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find((root / "h.sqlite").string() + ": "), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("damaged"), std::string::npos) << r.output;
    EXPECT_NE(r.output.find("this run is not in the history"), std::string::npos) << r.output;
    EXPECT_EQ(read_results(root / "a").cases.size(), 1u);
}

TEST(HistoryCommand, ImportingARunsFolderAfterTheRunStoredItAddsNothing) {
    const fs::path root = lt::temporary_folder("history-reimport");
    const std::string history = " --history " + (root / "h.sqlite").string();
    ASSERT_EQ(lt::run_litbench(tiny_run + " --out " + (root / "a").string() + history).exit_code, 0);
    const auto again = lt::run_litbench("history import " + (root / "a").string() + history);
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_NE(again.output.find("0 of 1 runs added"), std::string::npos) << again.output;
}

TEST(HistoryCommand, TheReportDrawsEachFamilysRatioOverRunsFromTheTrendsInResults) {
    const fs::path root = lt::temporary_folder("history-report");
    const std::string history = " --history " + (root / "h.sqlite").string();
    const std::string two_members = "run --filter '^spot/(cos|acos)@' --size 32x24 --cpu-min-time 0.01 --timeout 0.2 --min-samples 6 "
                                    "--no-chart --no-reference --cache '' --quiet";
    for (const char* name : {"a", "b"}) ASSERT_EQ(lt::run_litbench(two_members + " --out " + (root / name).string() + history).exit_code, 0);
    const auto charted = lt::run_litbench("chart " + (root / "b").string());
    ASSERT_EQ(charted.exit_code, 0) << charted.output;
    EXPECT_TRUE(fs::exists(root / "b" / "charts" / "history-spot.png"));
    const std::string report = lt::read_text(root / "b" / "report.html");
    EXPECT_NE(report.find("History: ratios over this device"), std::string::npos);
    EXPECT_NE(report.find("Steps found in this device"), std::string::npos);
}
