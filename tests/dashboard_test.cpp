// Dashboards: `litbench export` of the checked-in small run as Google
// Benchmark aggregates (one entry per case, read by Google Benchmark's own
// compare.py) and as Bencher Metric Format (its documented shape).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "results/run_results.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

const fs::path small_run = fs::path(LITBENCH_TEST_DATA) / "small-run";

nlohmann::json exported(const std::string& format, const fs::path& file) {
    const auto r = lt::run_litbench("export --format " + format + " " + small_run.string() + " -o " + file.string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

}  // namespace

TEST(Export, GbenchAggregatesHasOneEntryPerCase) {
    const fs::path folder = lt::temporary_folder("export-gbench");
    const RunResults run = read_results(small_run);
    const nlohmann::json j = exported("gbench-aggregates", folder / "gbench.json");
    ASSERT_EQ(j["benchmarks"].size(), run.cases.size());
    for (std::size_t i = 0; i < run.cases.size(); ++i) {
        const auto& e = j["benchmarks"][i];
        EXPECT_EQ(e["name"], run.cases[i].id + "_median");
        EXPECT_EQ(e["run_type"], "aggregate");
        EXPECT_EQ(e["time_unit"], "ns");
        EXPECT_DOUBLE_EQ(e["real_time"].get<double>(), run.cases[i].median_ns);
    }
    EXPECT_EQ(j["context"]["gl_renderer"], run.context.gl_renderer);
    EXPECT_EQ(read_results(folder / "gbench.json").cases.size(), run.cases.size()) << "litbench reads it back too";

    if (!fs::exists("/usr/share/benchmark/compare.py")) GTEST_SKIP() << "libbenchmark-tools not installed";
    if (lt::run_shell("/usr/bin/python3 -c 'import scipy'").exit_code != 0) GTEST_SKIP() << "python3-scipy not installed";
    const auto cmp = lt::run_shell("/usr/bin/python3 /usr/share/benchmark/compare.py benchmarks " + (folder / "gbench.json").string() + " " +
                                   (folder / "gbench.json").string());
    EXPECT_EQ(cmp.exit_code, 0) << cmp.output;
    for (const auto& c : run.cases) EXPECT_NE(cmp.output.find(c.id + "_median"), std::string::npos) << c.id << "\n" << cmp.output;
}

// https://bencher.dev/docs/reference/bencher-metric-format: {benchmark: {measure: {value, lower_value, upper_value}}}.
TEST(Export, BencherMetricFormatCarriesTheMedianAndItsInterval) {
    const fs::path folder = lt::temporary_folder("export-bencher");
    const RunResults run = read_results(small_run);
    const nlohmann::json j = exported("bencher", folder / "bencher.json");
    ASSERT_TRUE(j.is_object());
    EXPECT_EQ(j.size(), run.cases.size());
    for (const CaseResult& c : run.cases) {
        ASSERT_TRUE(j.contains(c.id)) << c.id;
        const auto& benchmark = j[c.id];
        ASSERT_EQ(benchmark.size(), 1u) << "one measure";
        const auto& latency = benchmark["latency"];
        ASSERT_TRUE(latency.is_object()) << benchmark;
        for (const auto& [key, value] : latency.items()) {
            EXPECT_TRUE(key == "value" || key == "lower_value" || key == "upper_value") << key;
            EXPECT_TRUE(value.is_number()) << key;
        }
        EXPECT_DOUBLE_EQ(latency["value"].get<double>(), c.median_ns);
        EXPECT_DOUBLE_EQ(latency["lower_value"].get<double>(), c.ci_low_ns);
        EXPECT_DOUBLE_EQ(latency["upper_value"].get<double>(), c.ci_high_ns);
        EXPECT_LE(latency["lower_value"].get<double>(), latency["value"].get<double>());
        EXPECT_GE(latency["upper_value"].get<double>(), latency["value"].get<double>());
    }
}

TEST(Export, UnknownFormatExitsTwoNamingIt) {
    const auto r = lt::run_litbench("export --format csv " + small_run.string());
    EXPECT_EQ(r.exit_code, 2) << r.output;
    EXPECT_NE(r.output.find("--format 'csv': expected gbench-aggregates or bencher"), std::string::npos) << r.output;
}
