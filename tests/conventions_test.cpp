// Conventions users bring: nvbench's --axis forms, --max-noise as a percentage,
// the ETA in a CI log, and charts redrawn only when their inputs change.
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/parse.hpp"
#include "results/run_results.hpp"
#include "sweep/axis_values.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

std::vector<std::string> values(const std::string& text) { return parse_axis_argument(text).values; }

std::string read_bytes(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream bytes;
    bytes << in.rdbuf();
    return bytes.str();
}

}  // namespace

// nvbench's docs/cli_help_axis.md: [2:10:2] is 2, 4, 6, 8, 10; [pow2]=[2:10:2] is 4 .. 1024.
TEST(AxisArgument, NvbenchRangesIncludeTheStop) {
    EXPECT_EQ(values("lights=[2:10:2]"), (std::vector<std::string>{"2", "4", "6", "8", "10"}));
    EXPECT_EQ(values("lights=[1:64:2]").back(), "63") << "the stop only when a step lands on it";
    EXPECT_EQ(values("lights=[1:64:2]").size(), 32u);
    EXPECT_EQ(values("lights=[1:4]"), (std::vector<std::string>{"1", "2", "3", "4"}));
    EXPECT_EQ(values("shininess=[0.5:1:0.25]"), (std::vector<std::string>{"0.5", "0.75", "1"}));
    EXPECT_EQ(values("shininess=[0.5:1:0.1]").size(), 6u) << "0.5 + 5 * 0.1 rounds just above 1 and still counts";
    EXPECT_EQ(parse_axis_argument("lights=[2:10:2]").name, "lights");
}

TEST(AxisArgument, PowersOfTwoAndLists) {
    const AxisArgument pow2 = parse_axis_argument("lights[pow2]=[0:6]");
    EXPECT_EQ(pow2.name, "lights");
    EXPECT_EQ(pow2.values, (std::vector<std::string>{"1", "2", "4", "8", "16", "32", "64"}));
    EXPECT_EQ(values("lights[pow2]=[2:10:2]"), (std::vector<std::string>{"4", "16", "64", "256", "1024"}));
    EXPECT_EQ(values("lights[pow2]=[4,6]"), (std::vector<std::string>{"16", "64"}));
    EXPECT_EQ(values("lights[pow2]=3"), (std::vector<std::string>{"8"}));
    EXPECT_EQ(values("lights=[1,8,64]"), (std::vector<std::string>{"1", "8", "64"}));
    EXPECT_EQ(values("lights=1,8,64"), (std::vector<std::string>{"1", "8", "64"}));
    EXPECT_EQ(values("size=320x240,640x480"), (std::vector<std::string>{"320x240", "640x480"}));
}

TEST(AxisArgument, MalformedFormsNameTheArgument) {
    for (const std::string bad : {"lights", "lights=", "=4", "lights=[1:8:0]", "lights=[8:1]", "lights=[1:2:3:4]", "lights=[a:8]",
                                  "lights[pow3]=[0:2]", "lights[pow2]=[0.5]", "lights[pow2]=[0:40]", "lights=[]", "lights=[0:1e9]",
                                  // found by fuzzing: integers past long long, cast undefined
                                  "lights=[7:0866666646666666666666:08666666766666669]"}) {
        try {
            parse_axis_argument(bad);
            ADD_FAILURE() << "accepted " << bad;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("--axis '" + bad + "'"), std::string::npos) << e.what();
        }
    }
    try {
        parse_axis_argument("lights=[1:100000000000000000000:1000000000000000000]");
        ADD_FAILURE() << "an integer range past 2^53 was accepted";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("an integer range must stay within +-9007199254740992"), std::string::npos) << e.what();
    }
}

// The one size parser, tested as Google Benchmark tests its flag parsers:
// every way a size can be malformed, one by one.
TEST(SizeParser, TwoPositiveWholeIntegersAroundOneX) {
    EXPECT_EQ(parse_size("800x600"), (std::pair{800, 600}));
    EXPECT_EQ(parse_size("1x1"), (std::pair{1, 1}));
    for (const char* bad : {"800x600abc", "800", "x600", "800x", "0x600", "800x0", "-1x5", "800X600", " 800x600", "800x600 ",
                            "800x600x3", "8e2x600", "800.0x600", "99999999999x1", "+800x600", ""})
        EXPECT_FALSE(parse_size(bad)) << "accepted '" << bad << "'";
}

TEST(MaxNoise, PercentOrFraction) {
    EXPECT_DOUBLE_EQ(parse_fraction("--max-noise", "2%"), 0.02);
    EXPECT_DOUBLE_EQ(parse_fraction("--max-noise", "0.02"), 0.02);
    EXPECT_THROW(parse_fraction("--max-noise", "2 %"), InputError);
    EXPECT_THROW(parse_fraction("--max-noise", "%"), InputError);
    const auto help = lt::run_litbench("run --help");
    EXPECT_NE(help.output.find("2%"), std::string::npos) << help.output;
    EXPECT_NE(help.output.find("ratio to the baseline"), std::string::npos) << "says what it bounds\n" << help.output;
    const auto bad = lt::run_litbench("run --max-noise 2pc --list");
    EXPECT_EQ(bad.exit_code, 2) << bad.output;
    EXPECT_NE(bad.output.find("--max-noise: '2pc'"), std::string::npos) << bad.output;
}

// A run whose stderr is a pipe, as in CI: each progress line carries the ETA;
// 5% is read as 0.05; the context names the commit and version.
TEST(RunLog, NonTerminalProgressShowsTheEtaAndTheContextTheBuild) {
    const fs::path out = lt::temporary_folder("run-log");
    const auto r = lt::run_litbench("run --filter '^(spot/cos|directional/branch)@' --size 64x48 --max-noise 5% --min-samples 6 --timeout 0.3 "
                                    "--cpu-min-time 0.01 --no-chart --no-reference --cache '' --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(\[0/\d+\] \S+ \(\d+ s elapsed, ETA after the first group\))"))) << r.output;
    EXPECT_TRUE(std::regex_search(r.output, std::regex(R"(\[[1-9]\d*/\d+\] \S+ \(\d+ s elapsed, ETA \d+ s\))"))) << r.output;
    const RunResults results = read_results(out);
    ASSERT_TRUE(results.context.settings);
    EXPECT_DOUBLE_EQ(results.context.settings->max_noise, 0.05);
    EXPECT_EQ(results.context.litbench_version, LITBENCH_VERSION);
    const std::string commit = results.context.git_commit;
    EXPECT_FALSE(commit.empty());
    EXPECT_EQ(results.context.git_dirty, commit.ends_with("-dirty")) << commit;
#ifdef NDEBUG
    EXPECT_EQ(results.context.library_build_type, "release");
#else
    EXPECT_EQ(results.context.library_build_type, "debug");
#endif
}

// A cached rerun copies every chart; a changed case redraws only the charts that draw it.
TEST(ChartCache, UnchangedChartsAreCopiedChangedOnesRedrawn) {
    const fs::path folder = lt::temporary_folder("chart-cache");
    const fs::path cache = folder / "cache";
    const auto charted = [&](const std::string& name) {
        fs::copy(fs::path(LITBENCH_TEST_DATA) / "small-run", folder / name, fs::copy_options::recursive);
        return folder / name;
    };
    const fs::path first = charted("first");
    const auto drawn = lt::run_litbench("chart --cache " + cache.string() + " " + first.string());
    ASSERT_EQ(drawn.exit_code, 0) << drawn.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(drawn.output, m, std::regex(R"(wrote (\d+) charts .* \(0 unchanged)"))) << drawn.output;
    const int charts = std::stoi(m[1]);

    const fs::path second = charted("second");
    const auto copied = lt::run_litbench("chart --cache " + cache.string() + " " + second.string());
    ASSERT_EQ(copied.exit_code, 0) << copied.output;
    EXPECT_NE(copied.output.find(fmt::format("wrote {} charts", charts)), std::string::npos) << copied.output;
    EXPECT_NE(copied.output.find(fmt::format("({} unchanged", charts)), std::string::npos) << copied.output;
    for (const auto& entry : fs::directory_iterator(first / "charts"))
        EXPECT_EQ(read_bytes(entry.path()), read_bytes(second / "charts" / entry.path().filename())) << entry.path().filename();

    // One case of the spot group twice as slow: its family's forest plot and the all-cases chart change, the others do not.
    const fs::path third = charted("third");
    nlohmann::json j = nlohmann::json::parse(read_bytes(third / "results.json"));
    for (auto& e : j["benchmarks"])
        if (e["run_name"] == "spot/acos@spot" && e["run_type"] == "aggregate")
            for (const char* key : {"real_time", "ratio", "ratio_low", "ratio_high"}) e[key] = e[key].get<double>() * 2;
    std::ofstream(third / "results.json") << j.dump();
    const auto redrawn = lt::run_litbench("chart --cache " + cache.string() + " " + third.string());
    ASSERT_EQ(redrawn.exit_code, 0) << redrawn.output;
    ASSERT_TRUE(std::regex_search(redrawn.output, m, std::regex(R"(\((\d+) unchanged)"))) << redrawn.output;
    const int unchanged = std::stoi(m[1]);
    EXPECT_LT(unchanged, charts);
    EXPECT_GE(unchanged, charts - 3) << "only spot's forest plot, time-vs-error and spot's precision chart may change";
    EXPECT_NE(read_bytes(third / "charts/forest-spot.png"), read_bytes(first / "charts/forest-spot.png"));
    EXPECT_EQ(read_bytes(third / "charts/lights-multilight@multilight.png"), read_bytes(first / "charts/lights-multilight@multilight.png"));
}
