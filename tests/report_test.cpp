// `litbench chart` and `compare --chart`: the charts and report.html drawn by
// bench/report/charts.py from a small run checked in under tests/data/small-run
// (made with the real tool at 64x48; its images/ hold the PNGs and heatmaps of
// two families). The report is also opened in headless Chromium, when installed
// (in CI always), to see that every image it shows really loads.
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <set>
#include <sstream>

#include <OpenImageIO/imageio.h>
#include <fmt/core.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "results/run_results.hpp"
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

// One chart of each kind, named after what the checked-in run holds: a family's
// forest plot of ratios, a light-count sweep, every case against its error, a family's
// precision history, a resolution sweep and a tessellation sweep.
const char* const one_chart_per_kind[] = {
    "forest-spot",              "lights-multilight@multilight",     "time-vs-error",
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
    EXPECT_NE(report.find("images/spot_cos%40spot--vs--reference.heat-"), std::string::npos) << "and their heatmaps";
    EXPECT_NE(report.find("llvmpipe"), std::string::npos) << "the device is named";
}

// The tests that need a browser: optional on a desktop, mandatory in CI
// (CI's scripts/fresh-debian-check installs chromium and sets LITBENCH_REQUIRE_CHROMIUM=1).
#define LITBENCH_NEEDS_CHROMIUM()                                                                                            \
    if (!fs::exists("/usr/bin/chromium")) {                                                                                 \
        const std::string how = "/usr/bin/chromium is not installed: on Debian `apt-get install chromium` (docs/setup.md)"; \
        if (std::getenv("LITBENCH_REQUIRE_CHROMIUM")) FAIL() << how << "; LITBENCH_REQUIRE_CHROMIUM is set, so this test must run"; \
        GTEST_SKIP() << how;                                                                                                 \
    }

namespace {

// Headless Chromium on `page` in a 1400x900 window: `flag` is --dump-dom (with `to` the file it prints into) or --screenshot=FILE.
// What the report's script says of the findings table's box (report_page.py's IMAGE_CHECK).
const std::regex layout_check(R"(findings table from (\d+) to (\d+) px, right edge at (\d+) px, of a (\d+)x(\d+) window; (\d+) families)");

lt::CommandResult chromium(const fs::path& page, const std::string& flag, const fs::path& to = {}) {
    const fs::path profile = page.parent_path().parent_path() / "chromium-profile";
    return lt::run_shell(
        "timeout 120 /usr/bin/chromium --headless --no-sandbox --disable-gpu --disable-quic --no-first-run "
        "--disable-background-networking --disable-component-update --disable-sync --hide-scrollbars --user-data-dir=" +
        profile.string() + " --window-size=1400,900 --virtual-time-budget=5000 " + flag + " file://" + page.string() +
        (to.empty() ? "" : " > " + to.string()));
}

}  // namespace

TEST(Report, EveryImageLoadsInHeadlessChromium) {
    LITBENCH_NEEDS_CHROMIUM();
    const fs::path folder = charted_small_run("browser");
    const fs::path dom = folder.parent_path() / "dom.html";
    // The report's one script writes the verdict into the page once everything
    // loaded; --dump-dom prints the page after that.
    const lt::CommandResult r = chromium(folder / "report.html", "--dump-dom", dom);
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

// The first screen is the answer: in a 1400x900 window the findings table
// ends above the fold and has one row per family the run measured.
TEST(Report, TheFindingsTableIsTheFirstScreenOneRowPerFamily) {
    LITBENCH_NEEDS_CHROMIUM();
    const fs::path folder = charted_small_run("first-screen");
    const std::string report = read_text(folder / "report.html");
    EXPECT_LT(report.find("id=\"findings\""), report.find("<h2>Per group")) << "the findings come before the details";
    EXPECT_LT(report.find("<h2>Appendix</h2>"), report.find("<h2>Device and settings</h2>")) << "and the device and settings last";
    const fs::path dom = folder.parent_path() / "first-screen.html";
    const lt::CommandResult r = chromium(folder / "report.html", "--dump-dom", dom);
    ASSERT_EQ(r.exit_code, 0) << r.output;
    std::smatch m;
    const std::string page = read_text(dom);
    ASSERT_TRUE(std::regex_search(page, m, layout_check)) << page.substr(0, 3000);
    EXPECT_EQ(m[4], "1400");
    // The fold is the 900 px the screenshot below shows (headless Chromium's own window height is less, m[5]).
    EXPECT_LT(std::stoi(m[2]), 900) << "the findings table's bottom is above the fold; window height " << m[5];
    EXPECT_LE(std::stoi(m[3]), 1400) << "and its right edge inside the window";
    // small-run measured four families: interpolation, multilight, point and spot.
    EXPECT_EQ(std::stoi(m[6]), 4);
    for (const char* family : {"interpolation", "multilight", "point", "spot"})
        EXPECT_NE(page.find(std::string("<th class=\"family\">") + family + "</th>"), std::string::npos) << family;
    // And the screenshot a reader would see: 1400x900, as the window was.
    const fs::path png = folder.parent_path() / "first-screen.png";
    ASSERT_EQ(chromium(folder / "report.html", "--screenshot=" + png.string()).exit_code, 0);
    const auto input = OIIO_NAMESPACE::ImageInput::open(png.string());
    ASSERT_TRUE(input) << png;
    EXPECT_EQ(input->spec().width, 1400);
    EXPECT_EQ(input->spec().height, 900);
}

// The same on a run the size of the main job (tests/data/main-job-run: the
// main job's results.json, its samples left out): 15 rows of 11 families,
// each one line but where its place wraps, the notes a click away.
TEST(Report, AMainJobSizedFindingsTableFitsTheFirstScreen) {
    LITBENCH_NEEDS_CHROMIUM();
    const fs::path folder = lt::temporary_folder("main-job-screen") / "run";
    fs::create_directories(folder);
    fs::copy(fs::path(LITBENCH_TEST_DATA) / "main-job-run" / "results.json", folder / "results.json");
    // Its findings and analysis as the main job wrote them: drawn, not computed again.
    // The script as a user runs it: its #! line keeps bytecode out of the source tree.
    const lt::CommandResult drawn = lt::run_shell((fs::path(LITBENCH_DATA_DIR) / "bench/report/charts.py").string() + " " + folder.string());
    ASSERT_EQ(drawn.exit_code, 0) << drawn.output;
    const nlohmann::json results = nlohmann::json::parse(read_text(folder / "results.json"));
    std::set<std::string> families;
    for (const auto& f : results["findings"]) families.insert(f["family"].get<std::string>());
    ASSERT_GE(results["findings"].size(), 15u) << "a main job's findings";
    const fs::path dom = folder.parent_path() / "dom.html";
    ASSERT_EQ(chromium(folder / "report.html", "--dump-dom", dom).exit_code, 0);
    std::smatch m;
    const std::string page = read_text(dom);
    ASSERT_TRUE(std::regex_search(page, m, layout_check)) << page.substr(0, 3000);
    EXPECT_LT(std::stoi(m[2]), 900) << "the whole findings table above the fold";
    EXPECT_LE(std::stoi(m[3]), 1400) << "and inside the window's width";
    EXPECT_EQ(std::stoul(m[6]), families.size());
}

TEST(Report, EveryNumberInTheReportIsFormatted) {
    const fs::path folder = charted_small_run("formatted");
    std::string text = std::regex_replace(read_text(folder / "report.html"), std::regex("<style>[\\s\\S]*?</style>|<script>[\\s\\S]*?</script>"), "");
    text = std::regex_replace(text, std::regex("<[^>]*>"), " ");  // attributes hold file names, not numbers a reader reads
    EXPECT_EQ(text.find("None"), std::string::npos);
    std::smatch m;
    // No float with more than three significant figures (a raw 5.569966059999999 or 0.7277543849999999), no exponent notation.
    EXPECT_FALSE(std::regex_search(text, m, std::regex(R"((^|[^\w.])\d*[1-9]\d*\.\d{4,}|\d\.\d+e[-+]\d+)"))) << m[0];
    EXPECT_FALSE(std::regex_search(text, m, std::regex(R"(0\.0*[1-9]\d{3,})"))) << m[0];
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

// A real light sweep, counted: the report explains its cost. The cost
// model's table, the light chart's model lines and the chart of time against
// static instruction count come from what litbench wrote into results.json.
TEST(Report, AMeasuredLightSweepGetsItsCostModelAndTheInstructionChart) {
    const fs::path out = lt::temporary_folder("counted-sweep") / "run";
    const lt::CommandResult r = lt::run_litbench("run --filter '^multilight/(array|array-max)@multilight/' --axis lights=1,4,16 "
                                                 "--size 64x48 --timeout 0.2 --max-noise 20% --cache '' --quiet --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const nlohmann::json results = nlohmann::json::parse(read_text(out / "results.json"));
    ASSERT_EQ(results["cost_model"].size(), 2u);
    for (const auto& fit : results["cost_model"]) {
        EXPECT_EQ(fit["basis"], "anchor") << "every case has its ratio to the anchor of its rounds";
        EXPECT_EQ(fit["light_count_in_code"], fit["variant"] == "multilight/array") << fit.dump();
    }
    ASSERT_EQ(results["light_sweeps"].size(), 1u) << results["light_sweeps"].dump();
    ASSERT_EQ(results["light_sweeps"][0]["lines"].size(), 1u) << "a line for the one code, none for a code per count";
    EXPECT_EQ(results["light_sweeps"][0]["lines"][0]["variant"], "multilight/array-max");
    EXPECT_GT(fs::file_size(out / "charts" / "instructions-multilight.png"), 1000u);
    EXPECT_GT(fs::file_size(out / "charts" / "lights-multilight@multilight.svg"), 1000u);
    const std::string report = read_text(out / "report.html");
    EXPECT_NE(report.find("Why: the cost model"), std::string::npos);
    // At 64x48 and 20% noise a term's interval may hold 0: the report then says so after its unit.
    EXPECT_TRUE(std::regex_search(report, std::regex("ns/fragment/light( \\(undetermined: its interval holds 0\\))?</td>")))
        << "each fit's per-light term with its interval";
    EXPECT_NE(report.find("charts/instructions-multilight.png"), std::string::npos);
    EXPECT_NE(report.find("(a code per light count)"), std::string::npos) << "the compile-time array's caveat";
    // The rows the analysis wrote, in summary.md as in the report (its × is escaped by neither).
    const std::string summary = read_text(out / "summary.md");
    ASSERT_EQ(results["analysis"]["cost_rows"].size(), 2u);
    for (const auto& row : results["analysis"]["cost_rows"]) {
        EXPECT_NE(summary.find(row["terms"].get<std::string>()), std::string::npos) << row["terms"];
        EXPECT_NE(report.find(row["terms"].get<std::string>()), std::string::npos) << row["terms"];
    }
}

// The charts read results through results_reader.py, which knows the schema
// it was written for; litbench refuses a newer file before the charts run,
// so the script is run here directly, as a user may.
TEST(Report, TheChartsRefuseANewerSchemaAndLeaveNoBytecodeInTheSourceTree) {
    const fs::path folder = copy_of_small_run("newer-schema");
    std::string text = read_text(folder / "results.json");
    ASSERT_EQ(text.find("schema_version"), std::string::npos) << "written before versions: it reads as version 1";
    text.replace(text.find('{'), 1, fmt::format("{{\"schema_version\": {}, ", litbench::results_schema_version + 1));
    std::ofstream(folder / "results.json") << text;
    const fs::path report = fs::path(LITBENCH_DATA_DIR) / "bench" / "report";
    const lt::CommandResult r = lt::run_shell((report / "charts.py").string() + " " + folder.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find(fmt::format("schema_version {} is newer than these charts read ({})", litbench::results_schema_version + 1,
                                        litbench::results_schema_version)),
              std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(folder / "report.html"));
    EXPECT_FALSE(fs::exists(report / "__pycache__")) << "the chart modules write no bytecode beside themselves";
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

// The chart draws the verdicts compare computed, read from the file beside
// it: every ratio and interval there is the one compare reports.
TEST(Report, CompareChartDrawsExactlyTheIntervalsComparePrints) {
    const fs::path before = copy_of_small_run("compare-exact-before");
    const fs::path after = copy_of_small_run("compare-exact-after");
    const fs::path reported = after / "reported.json";
    const lt::CommandResult r = lt::run_litbench("compare " + before.string() + " " + after.string() + " --chart --json " + reported.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const auto benchmarks = [](const fs::path& file) {
        const nlohmann::json verdicts = nlohmann::json::parse(lt::read_text(file));
        nlohmann::json rows = nlohmann::json::array();
        for (const auto& b : verdicts.at("benchmarks"))
            rows.push_back({b.at("id"), b.at("ratio"), b.at("ci_low"), b.at("ci_high"), b.at("basis")});
        return rows;
    };
    const nlohmann::json drawn = benchmarks(after / "compare-vs-small-run.json"), printed = benchmarks(reported);
    ASSERT_FALSE(printed.empty());
    EXPECT_EQ(drawn, printed);
}
