// `litbench chart` and `compare --chart`: the charts and report.html drawn by
// bench/report/charts.py from a small run checked in under tests/data/small-run
// (made with the real tool at 64x48; its images/ hold the PNGs and heatmaps of
// two families). The report is also opened in headless Chromium, when installed
// (in CI always), to see that every image it shows really loads.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <gtest/gtest.h>

#include "test_support.hpp"

namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

const fs::path small_run = fs::path(LITBENCH_TEST_DATA) / "small-run";

std::string read_text(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

// The checked-in run copied into a fresh folder: the charts are written next to the results.
fs::path copy_of_small_run(const std::string& name) {
    const fs::path folder = lt::temporary_folder(name) / "small-run";
    fs::copy(small_run, folder, fs::copy_options::recursive);
    return folder;
}

fs::path charted_small_run(const std::string& name) {
    const fs::path folder = copy_of_small_run(name);
    const lt::CommandResult r = lt::run_litbench("chart " + folder.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find((folder / "report.html").string()), std::string::npos) << "prints the report's path\n" << r.output;
    return folder;
}

// One chart of each kind, named after what the checked-in run holds: a group of
// three variants, a light-count sweep, every case against its error, a family's
// precision history, a resolution sweep and a tessellation sweep.
const char* const one_chart_per_kind[] = {
    "group-spot@spot",          "lights-multilight@multilight",     "time-vs-error",
    "precision-spot",           "resolution-point@pointlight",      "tessellation-interpolation@gouraud",
};

}  // namespace

TEST(Report, ChartsOfEveryKindAsPngAndSvgAndTheReportShowsThem) {
    const fs::path folder = charted_small_run("charts");
    const std::string report = read_text(folder / "report.html");
    ASSERT_FALSE(report.empty()) << "no report.html in " << folder;
    for (const std::string stem : one_chart_per_kind) {
        EXPECT_GT(fs::file_size(folder / "charts" / (stem + ".png")), 1000u) << stem;
        EXPECT_GT(fs::file_size(folder / "charts" / (stem + ".svg")), 1000u) << stem;
    }
    // Every chart written is in the report, under its relative path (as the page URL-encodes it).
    int charts = 0;
    for (const auto& entry : fs::directory_iterator(folder / "charts")) {
        if (entry.path().extension() != ".png") continue;
        ++charts;
        EXPECT_TRUE(fs::exists(fs::path(entry.path()).replace_extension(".svg"))) << entry.path();
        std::string src = "charts/" + entry.path().filename().string();
        src = std::regex_replace(src, std::regex("@"), "%40");
        src = std::regex_replace(src, std::regex("="), "%3D");
        EXPECT_NE(report.find("src=\"" + src + "\""), std::string::npos) << src;
    }
    EXPECT_GE(charts, 6);
    EXPECT_NE(report.find("images/spot_cos%40spot.png"), std::string::npos) << "the image grid shows the run's images";
    EXPECT_NE(report.find("images/spot_cos%40spot.heat-"), std::string::npos) << "and their heatmaps";
    EXPECT_NE(report.find("llvmpipe"), std::string::npos) << "the device is named";
}

// The one test that needs a browser: optional on a desktop, mandatory in CI
// (.ci/run installs chromium and sets LITBENCH_REQUIRE_CHROMIUM=1).
TEST(Report, EveryImageLoadsInHeadlessChromium) {
    if (!fs::exists("/usr/bin/chromium")) {
        const std::string how = "/usr/bin/chromium is not installed: on Debian `apt-get install chromium` (docs/setup.md)";
        if (std::getenv("LITBENCH_REQUIRE_CHROMIUM")) FAIL() << how << "; LITBENCH_REQUIRE_CHROMIUM is set, so this test must run";
        GTEST_SKIP() << how;
    }
    const fs::path folder = charted_small_run("browser");
    const fs::path profile = folder.parent_path() / "chromium-profile";
    const fs::path dom = folder.parent_path() / "dom.html";
    // The report's one script writes the verdict into the page once everything
    // loaded; --dump-dom prints the page after that.
    const lt::CommandResult r = lt::run_shell(
        "timeout 120 /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync --user-data-dir=" + profile.string() +
        " --virtual-time-budget=5000 --dump-dom file://" + (folder / "report.html").string() + " > " + dom.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string page = read_text(dom);
    std::smatch m;
    ASSERT_TRUE(std::regex_search(page, m, std::regex("<p id=\"image-check\">([^<]*)</p>"))) << page.substr(0, 2000);
    const std::string verdict = m[1];
    ASSERT_TRUE(std::regex_match(verdict, m, std::regex("all ([0-9]+) images loaded"))) << verdict;
    const int loaded = std::stoi(m[1]);
    EXPECT_GT(loaded, 0);
    // And the check saw every <img> the report has.
    const std::string report = read_text(folder / "report.html");
    int images = 0;
    for (auto at = report.find("<img "); at != std::string::npos; at = report.find("<img ", at + 1)) ++images;
    EXPECT_EQ(loaded, images);
}

TEST(Report, MalformedResultsExitTwoNamingTheFileAndTheKey) {
    const struct {
        const char* text;
        const char* says;
    } malformed[] = {
        {R"({"benchmarks": [{"run_type": "aggregate", "aggregate_name": "median"}]})", "missing key 'run_name'"},
        {"this is not JSON {", "not JSON"},
        {R"({"context": {}})", "missing key 'benchmarks'"},
    };
    int i = 0;
    for (const auto& m : malformed) {
        const fs::path folder = lt::temporary_folder("malformed-" + std::to_string(i++));
        std::ofstream(folder / "results.json") << m.text;
        const lt::CommandResult r = lt::run_litbench("chart " + folder.string());
        EXPECT_EQ(r.exit_code, 2) << m.text << "\n" << r.output;
        EXPECT_NE(r.output.find((folder / "results.json").string()), std::string::npos) << r.output;
        EXPECT_NE(r.output.find(m.says), std::string::npos) << r.output;
        EXPECT_EQ(r.output.find("Traceback"), std::string::npos) << "one message, not a stack\n" << r.output;
        EXPECT_FALSE(fs::exists(folder / "report.html"));
    }
}

TEST(Report, CompareChartDrawsTheRatiosNextToAfter) {
    const fs::path before = copy_of_small_run("compare-before");
    const fs::path after = copy_of_small_run("compare-after");
    const lt::CommandResult r = lt::run_litbench("compare " + before.string() + " " + after.string() + " --chart");
    EXPECT_EQ(r.exit_code, 0) << "a run against itself is not slower\n" << r.output;
    const fs::path stem = after / "compare-vs-small-run";
    EXPECT_GT(fs::file_size(fs::path(stem).replace_extension(".png")), 1000u) << r.output;
    EXPECT_GT(fs::file_size(fs::path(stem).replace_extension(".svg")), 1000u) << r.output;
    EXPECT_NE(r.output.find(stem.string() + ".png"), std::string::npos) << "prints the chart's path\n" << r.output;
}
