// The report's "why" column shows what litbench wrote for a case against its
// baseline, and results from before the column still chart.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "results/run_results.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;
namespace fs = std::filesystem;

TEST(WhyColumn, ResultsCarryTheDifferenceFromTheBaselineAndTheReportShowsIt) {
    const fs::path folder = lt::temporary_folder("why-column") / "run";
    fs::copy(fs::path(LITBENCH_TEST_DATA) / "small-run", folder, fs::copy_options::recursive);
    litbench::RunResults run = litbench::read_results(folder);
    litbench::CaseResult* other = nullptr;
    for (auto& c : run.cases)
        if (c.id != c.baseline && !other) other = &c;
    ASSERT_NE(other, nullptr);
    for (auto& c : run.cases) {
        c.counts = litbench::FrameCounts{.fragment_invocations = c.id == other->id ? 1500u : 1000u, .covered_pixels = 900};
        c.lights = 1;
        c.instruction_mix = litbench::ProgramMix{};
        if (c.id == other->id) c.instruction_mix->fragment.transcendental = 1;
    }
    run.analysis = litbench::analyse_run(run);  // what a run, merge or chart computes once before writing
    litbench::write_results(folder, run);
    const auto j = nlohmann::json::parse(lt::read_text(folder / "results.json"));
    std::string why;
    for (const auto& e : j["benchmarks"])
        if (e["run_type"] == "aggregate" && e["run_name"] == other->id) why = e.value("why", "");
    EXPECT_EQ(why, "fragments x1.500; +1 transcendental");
    const lt::CommandResult r = lt::run_litbench("chart " + folder.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const std::string html = lt::read_text(folder / "report.html");
    EXPECT_NE(html.find("<th>why</th>"), std::string::npos);
    EXPECT_NE(html.find("fragments x1.500; +1 transcendental"), std::string::npos);
}
