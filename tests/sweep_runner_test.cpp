// `run` end to end (run/sweep_runner.hpp's SweepRunner behind the CLI): the
// files it writes, paired visits with the anchor and an A/A copy, a shared
// target, a killed run resumed. What they measured is read back from
// results.json; the console is asserted only where it is the feature (the
// --verbose tables, compare's gate line).
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <map>
#include <set>
#include <string>
#include <thread>

#include <fmt/core.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compare/image_diff.hpp"
#include "core/file_stem.hpp"
#include "image/image.hpp"
#include "measure/timer_mode.hpp"
#include "results/compare_runs.hpp"
#include "results/run_analysis.hpp"
#include "results/run_results.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

nlohmann::json read_json(const fs::path& file) {
    std::ifstream in(file);
    return nlohmann::json::parse(in);
}

}  // namespace

// The acceptance run: files written, the tables printed (--verbose), Google Benchmark's compare.py loads it.
TEST(Run, DirectionalSweepWritesResultsThatCompareLoads) {
    const auto out = lt::temporary_folder("run-directional");
    const auto result = lt::run_litbench("run --verbose --filter '^directional/(branch|wmul)@directional' --max-noise 0.02 --size 200x150 "
                                         "--cpu-min-time 0.01 --no-chart --cache '' --out " + out.string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
    for (const char* f : {"results.json", "samples.csv", "summary.md"}) EXPECT_TRUE(fs::exists(out / f)) << f;
    EXPECT_NE(result.output.find("| directional/branch |"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("measured frames"), std::string::npos);
    const RunResults r = read_results(out);
    ASSERT_EQ(r.cases.size(), 2u);
    for (const auto& c : r.cases) {
        EXPECT_GE(c.samples_ns.size(), 10u);
        EXPECT_LE(c.ci_low_ns, c.median_ns);
        EXPECT_GE(c.ci_high_ns, c.median_ns);
        EXPECT_GT(c.cpu_wall_ns, 0);
        ASSERT_TRUE(c.reference);
        EXPECT_LT(c.reference->max_abs, 1e-3);
    }
    if (!fs::exists("/usr/share/benchmark/compare.py")) GTEST_SKIP() << "libbenchmark-tools not installed";
    const auto cmp = lt::run_shell("/usr/bin/python3 /usr/share/benchmark/compare.py benchmarks " + (out / "results.json").string() + " " +
                                   (out / "results.json").string());
    EXPECT_EQ(cmp.exit_code, 0) << cmp.output;
    EXPECT_NE(cmp.output.find("directional/wmul@directional"), std::string::npos) << cmp.output;
    const auto ours = lt::run_litbench("compare " + out.string() + " " + out.string() + " --json " + (out / "compare.json").string());
    EXPECT_EQ(ours.exit_code, 0) << ours.output;
    const nlohmann::json verdicts = read_json(out / "compare.json");
    for (const auto& c : verdicts.at("benchmarks")) EXPECT_NE(c.at("verdict"), to_string(Verdict::slower)) << c;
    EXPECT_NE(ours.output.find("gate: no case called faster or slower: exit 0"), std::string::npos) << ours.output;
    const auto bad_gate = lt::run_litbench("compare --gate strict " + out.string() + " " + out.string());
    EXPECT_EQ(bad_gate.exit_code, 2) << bad_gate.output;
    EXPECT_NE(bad_gate.output.find("--gate"), std::string::npos) << bad_gate.output;
}

// Paired rounds over visits, with the anchor and an A/A copy: every member of
// the group keeps the same rounds, blocks and visits, the copy's GLSL is the
// baseline's byte for byte, and the run records its anchor and self-test.
TEST(Run, VisitsAndTheAaCopyArePairedRoundForRound) {
    const auto out = lt::temporary_folder("run-aa");
    const auto data = lt::temporary_folder("run-aa-data");  // a data folder of the user's own, which the run records
    for (const char* part : {"shaders", "variants"})
        fs::copy(fs::path(LITBENCH_DATA_DIR) / part, data / part, fs::copy_options::recursive);
    const auto result = lt::run_litbench("--data " + data.string() + " run --filter '^specular/(blinn|phong)@' --max-noise 0.02 --size 160x120 --visits 3 --aa . "
                                         "--timeout 0.6 --cpu-min-time 0.01 --no-chart --no-reference --cache '' --out " + out.string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const RunResults r = read_results(out);
    ASSERT_EQ(r.cases.size(), 3u);
    const CaseResult* copy = nullptr;
    const CaseResult* baseline = nullptr;
    for (const auto& c : r.cases) {
        if (c.aa_copy) copy = &c;
        if (c.id == c.baseline) baseline = &c;
        EXPECT_EQ(c.visits, 3);
        EXPECT_EQ(c.samples_ns.size(), r.cases.front().samples_ns.size()) << "members sampled alone";
        EXPECT_EQ(c.sample_visits, r.cases.front().sample_visits);
        EXPECT_EQ(*std::max_element(c.sample_visits.begin(), c.sample_visits.end()), 2);
        EXPECT_EQ(c.anchor_blocks.size(), c.block_visits.size());
        ASSERT_TRUE(c.anchor);
        EXPECT_GT(c.anchor->ratio, 0);
        EXPECT_LE(c.anchor->low, c.anchor->ratio);
        EXPECT_GE(c.anchor->high, c.anchor->ratio);
        if (c.id != c.baseline) {
            EXPECT_EQ(c.ratio_blocks.size(), c.block_visits.size());
            EXPECT_LE(c.ratio_low, c.ratio);
            EXPECT_GE(c.ratio_high, c.ratio);
        }
    }
    ASSERT_TRUE(copy && baseline);
    EXPECT_EQ(copy->source_hash, baseline->source_hash);
    EXPECT_EQ(copy->variant, baseline->variant + "~aa");
    ASSERT_TRUE(r.context.anchor);
    EXPECT_FALSE(r.context.anchor->hash.empty());
    EXPECT_GT(r.context.anchor->median_ns, 0);
    ASSERT_TRUE(r.context.settings);
    EXPECT_EQ(r.context.settings->data, fs::weakly_canonical(data).string()) << "for the commands its findings print";
    EXPECT_EQ(self_test(r.cases).pairs, 1u);
    const nlohmann::json recorded = read_json(out / "results.json").at("analysis").at("self_test");
    EXPECT_EQ(recorded.at("pairs"), 1) << "and results.json records it";
    // scripts/gpu-check reads it back from there, and fails when over one pair in ten was called different.
    const int called = recorded.at("called_different").get<int>();
    const auto summary = lt::run_shell((fs::path(LITBENCH_DATA_DIR) / "scripts/gpu-check-summary").string() + " " + (out / "results.json").string());
    EXPECT_EQ(summary.exit_code, called > 0 ? 1 : 0) << summary.output;
    EXPECT_NE(summary.output.find(fmt::format("A/A: {} of 1 identical pairs called different", called)), std::string::npos) << summary.output;
    if (r.context.timer) {
        EXPECT_NE(summary.output.find(std::string("clock: ") + to_string(r.context.timer->mode)), std::string::npos) << summary.output;
    }
    // A software renderer's "GPU" is the CPU, so the wall clock, decided
    // without a calibration that heavy load could tip from one run to the
    // next; a GPU's clock is whichever its calibration validated.
    ASSERT_TRUE(r.context.timer);
    if (r.context.software_renderer) {
        EXPECT_EQ(r.context.timer->mode, TimerMode::wall);
        EXPECT_NE(r.context.timer->reason.find("software renderer"), std::string::npos) << r.context.timer->reason;
        EXPECT_TRUE(r.context.calibration["device"].is_null()) << "no calibration runs on a software renderer";
    } else {
        EXPECT_GT(r.context.calibration["device"]["iterations"].get<int>(), 0) << r.context.calibration;
    }
    // Measured without the debug bit and with the drivers' threads off.
    EXPECT_EQ(r.context.measuring["debug_context"], false);
    EXPECT_EQ(r.context.measuring["driver_threads"]["mesa_glthread"]["value"], "false");
    EXPECT_EQ(r.context.measuring["driver_threads"]["__GL_THREADED_OPTIMIZATIONS"]["value"], "0");
    // Identical runs are identical on every basis.
    const auto same = lt::run_litbench("compare " + out.string() + " " + out.string() + " --json " + (out / "compare.json").string());
    EXPECT_EQ(same.exit_code, 0) << same.output;
    const nlohmann::json verdicts = read_json(out / "compare.json");
    std::set<std::string> bases;
    for (const auto& c : verdicts.at("benchmarks")) bases.insert(c.at("basis").get<std::string>());
    EXPECT_TRUE(bases.contains(to_string(Basis::baseline))) << same.output;
    EXPECT_TRUE(bases.contains(to_string(Basis::sibling))) << same.output;  // the baseline, against its A/A copy
}

// The members of a group draw into one shared target, and each is scored on
// its own frame: per-vertex Gouraud is far from the per-fragment reference,
// per-fragment shading is not, and their images differ.
TEST(Run, MembersSharingATargetAreEachScoredOnTheirOwnFrame) {
    const auto out = lt::temporary_folder("run-shared-target");
    const auto result = lt::run_litbench("run --filter '^interpolation/(gouraud|perfragment)@gouraud' --set tessellation=8 --set size=160x120 "
                                         "--max-noise 0.05 --timeout 0.3 --cpu-min-time 0.01 --no-chart "
                                         "--images --cache '' --out " + out.string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const RunResults r = read_results(out);
    ASSERT_EQ(r.cases.size(), 2u);
    std::map<std::string, const CaseResult*> by_variant;
    for (const auto& c : r.cases) by_variant[c.variant] = &c;
    ASSERT_TRUE(by_variant.contains("interpolation/gouraud") && by_variant.contains("interpolation/perfragment"));
    EXPECT_LT(by_variant["interpolation/perfragment"]->reference.value().max_abs, 1e-3);
    EXPECT_GT(by_variant["interpolation/gouraud"]->reference.value().max_abs, 0.05);
    const auto image = [&](const CaseResult& c) { return read_image(out / "images" / (case_file_stem(c.id) + ".exr")); };
    EXPECT_GT(diff_images(image(*by_variant["interpolation/gouraud"]), image(*by_variant["interpolation/perfragment"]), 0).max_abs, 0.05);
}

// Kill a run after its first group is written, then resume it.
TEST(Run, KilledRunKeepsFinishedGroupsAndResumes) {
    const auto out = lt::temporary_folder("run-resume");
    const std::string args = "run --filter '^toon/lecture@' --axis toon_levels=1,2,3,5 --size 96x72 --cpu-min-time 0.01 --no-chart --cache '' --out " +
                             out.string();
    const pid_t child = fork();
    if (child == 0) {
        const std::string command = std::string(LITBENCH_EXE) + " " + args + " > /dev/null 2>&1";
        execl("/bin/sh", "sh", "-c", ("exec " + command).c_str(), nullptr);
        _exit(127);
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    while (!fs::exists(out / "results.json") && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    kill(child, SIGKILL);
    int status = 0;
    waitpid(child, &status, 0);
    ASSERT_TRUE(fs::exists(out / "results.json")) << "the first group never finished";
    const std::size_t kept = read_results(out).cases.size();  // parses: the write was atomic
    EXPECT_GE(kept, 1u);

    const auto resumed = lt::run_litbench(args + " --resume");
    ASSERT_EQ(resumed.exit_code, 0) << resumed.output;
    const RunResults r = read_results(out);
    EXPECT_EQ(r.cases.size(), 4u);
    std::size_t reused = 0;
    for (const auto& c : r.cases) reused += c.reused;
    EXPECT_EQ(reused, kept);
}
