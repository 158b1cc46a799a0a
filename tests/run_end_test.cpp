// What `run` prints at its end: the findings, one line per family, a legend
// once and the warnings; the group tables only with --verbose, nothing but
// the findings with --quiet, and "N of N reused" for a rerun from the cache.
#include <regex>

#include <gtest/gtest.h>

#include "results/run_results.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

// The spot family (three variants, one group) at a size and precision that take a few seconds.
std::string spot_run(const fs::path& out, const std::string& cache, const std::string& extra = "",
                     const std::string& precision = "--timeout 2") {
    return "run --filter '^spot/(cos|acos|soft)@' --size 64x48 --cpu-min-time 0.01 --no-chart " +
           precision + " --cache '" + cache + "' --out " + out.string() + " " + extra;
}

std::size_t count(const std::string& text, const std::string& part) {
    std::size_t n = 0;
    for (auto at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
    return n;
}

}  // namespace

TEST(RunEnd, FindingsAndALegendOnceNotTablesAndACachedRerunSaysWhatItReused) {
    const fs::path folder = lt::temporary_folder("run-end");
    const std::string cache = (folder / "cache").string();
    const auto first = lt::run_litbench(spot_run(folder / "first", cache));
    ASSERT_EQ(first.exit_code, 0) << first.output;
    EXPECT_EQ(count(first.output, "\nspot (spot): "), 1u) << "one line for the one family\n" << first.output;
    EXPECT_EQ(count(first.output, "legend: "), 1u) << first.output;
    EXPECT_EQ(first.output.find("|---|"), std::string::npos) << "no markdown tables by default\n" << first.output;
    EXPECT_NE(first.output.find("\nclock: "), std::string::npos) << "the clock used is named\n" << first.output;
    EXPECT_EQ(first.output.find("reused"), std::string::npos) << first.output;
    const litbench::RunResults results = litbench::read_results(folder / "first");
    ASSERT_EQ(results.findings.size(), 1u) << "and the findings are in results.json";
    EXPECT_NE(first.output.find(litbench::finding_line(results.findings.front())), std::string::npos) << first.output;

    // The machine's load and clock, recorded at both ends; the warning is printed exactly when the start was busy.
    const auto& machine = results.context.machine;
    for (const auto& when : {machine.start, machine.end}) {
        ASSERT_TRUE(when);
        ASSERT_EQ(when->load_average.size(), 3u);
    }
    const bool busy = machine.start->load_average[0] > 0.5 * results.context.num_cpus;
    EXPECT_EQ(first.output.find("warning: the machine was busy: load average") != std::string::npos, busy) << first.output;

    const auto again = lt::run_litbench(spot_run(folder / "again", cache));
    ASSERT_EQ(again.exit_code, 0) << again.output;
    EXPECT_NE(again.output.find("3 of 3 reused"), std::string::npos) << again.output;
    EXPECT_EQ(again.output.find("clock: "), std::string::npos) << "nothing measured, no clock to report\n" << again.output;
    EXPECT_EQ(again.output.find("other 100"), std::string::npos) << again.output;
    EXPECT_EQ(count(again.output, "\nspot (spot): "), 1u) << again.output;
}

TEST(RunEnd, QuietPrintsOnlyTheFindingsAndEveryTimeoutIsAWarning) {
    const fs::path folder = lt::temporary_folder("run-quiet");
    // stderr carries the progress lines ("[1/3] ..."), stdout the one finding.
    const auto stdout_only = lt::run_shell("(" + std::string(LITBENCH_EXE) + " " + spot_run(folder / "quiet-stdout", "", "--quiet") + " 2>/dev/null)");
    ASSERT_EQ(stdout_only.exit_code, 0) << stdout_only.output;
    EXPECT_TRUE(std::regex_match(stdout_only.output, std::regex("spot \\(spot\\): [^\n]*\n\\s*"))) << stdout_only.output;

    // A precision no case can reach in 10 ms: every case times out, and the run says so.
    const auto starved = lt::run_litbench(spot_run(folder / "starved", "", "", "--max-noise 0.01% --timeout 0.01"));
    ASSERT_EQ(starved.exit_code, 0) << starved.output;
    EXPECT_NE(starved.output.find("warning: all of 3 measured cases timed out"), std::string::npos) << starved.output;
}
