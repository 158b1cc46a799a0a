// The run's analysis is computed once and rendered three times: the
// terminal's end of a run, summary.md and report.html say the same numbers
// and sentences, each taken from results.json's analysis (one results file,
// the checked-in small run charted by `litbench chart`).
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "results/run_results.hpp"
#include "results/summary_markdown.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;
namespace fs = std::filesystem;
using namespace litbench;

namespace {

// As Python's html.escape writes it.
std::string escaped(const std::string& text) {
    std::string out;
    for (const char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&#x27;"; break;
            default: out += c;
        }
    }
    return out;
}

struct Charted {
    fs::path folder;
    RunResults results;
    std::string summary, report;
};

Charted charted_small_run() {
    const fs::path folder = lt::temporary_folder("analysis") / "small-run";
    fs::copy(fs::path(LITBENCH_TEST_DATA) / "small-run", folder, fs::copy_options::recursive);
    const lt::CommandResult r = lt::run_litbench("chart " + folder.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    Charted c{.folder = folder, .results = read_results(folder), .summary = lt::read_text(folder / "summary.md"), .report = lt::read_text(folder / "report.html")};
    c.results.analysis = analyse_run(c.results);
    return c;
}

}  // namespace

TEST(RunAnalysis, TheTerminalTheSummaryAndTheReportSayTheSameThings) {
    const Charted c = charted_small_run();
    ASSERT_FALSE(c.results.findings.empty());
    const RunAnalysis& a = *c.results.analysis;
    const std::string terminal = run_end_text(c.results);
    for (const Finding& f : c.results.findings) {
        EXPECT_NE(terminal.find(finding_line(f)), std::string::npos) << finding_line(f);
        EXPECT_NE(c.summary.find(finding_line(f)), std::string::npos) << finding_line(f);
    }
    ASSERT_EQ(a.findings.size(), c.results.findings.size());
    for (const FindingCells& cells : a.findings)
        for (const std::string& cell : {cells.ratio, cells.ci_note, cells.verdict, cells.across_note, cells.groups_note, cells.same,
                                        cells.differing, cells.near_floor, cells.settle, cells.ref_p99, cells.ref_max, cells.stress})
            if (!cell.empty()) {
                EXPECT_NE(c.report.find(escaped(cell)), std::string::npos) << cell;
            }
    std::vector<std::string> sentences = {a.findings_legend, a.self_test_line};
    sentences.insert(sentences.end(), a.warnings.begin(), a.warnings.end());
    for (const std::string& s : sentences) {
        EXPECT_NE(terminal.find(s), std::string::npos) << s;
        EXPECT_NE(c.summary.find(s), std::string::npos) << s;
        EXPECT_NE(c.report.find(escaped(s)), std::string::npos) << s;
    }
    // The small run has no counted fragments, so no cost model: Report.AMeasuredLightSweep... holds its rows.
    for (const std::string& s : a.cost_model_notes) EXPECT_NE(c.report.find(escaped(s)), std::string::npos) << s;
    for (const CostRow& row : a.cost_rows) {
        EXPECT_NE(c.summary.find(row.terms), std::string::npos) << row.terms;
        EXPECT_NE(c.report.find(escaped(row.terms)), std::string::npos) << row.terms;
    }
}

// What results.json's analysis says is what analysing its cases again gives:
// written once, from the same numbers.
TEST(RunAnalysis, TheWrittenAnalysisIsTheAnalysisOfTheFilesCases) {
    const Charted c = charted_small_run();
    const nlohmann::json written = nlohmann::json::parse(lt::read_text(c.folder / "results.json")).at("analysis");
    EXPECT_EQ(written, sentences_json(*c.results.analysis));
    EXPECT_EQ(written.at("findings").size(), c.results.findings.size());
}
