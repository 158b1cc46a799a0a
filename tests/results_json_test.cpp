// results.json through its tables (results/json_fields.hpp): every field of a
// case, a finding and the context is written and read by one table, and comes
// back as it went, infinities and absent values included.
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>
#include <string>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "results/case_json.hpp"
#include "results/run_results.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;
using namespace litbench;
using nlohmann::json;

namespace {

constexpr double inf = std::numeric_limits<double>::infinity();

// Every member set away from its default, so that one the table forgot reads
// back as its default and the comparison fails. A new member goes here too.
CaseResult every_case_field() {
    CaseResult c{.id = "f/v@s/lights=4", .variant = "f/v", .family = "f", .scene = "s", .group = "f@s/lights=4",
                 .baseline = "f/base@s/lights=4", .axes = {{"lights", "4"}}, .width = 64, .height = 48};
    c.clock = TimerMode::flush;
    c.samples_ns = {1e6, 1.5e6, 2e6};
    c.noise_history = {{0.1, 0.5}, {0.2, 0.25}};
    c.median_ns = 1.5e6, c.mean_ns = 1.6e6, c.min_ns = 1e6, c.ci_low_ns = 1.4e6, c.ci_high_ns = 1.7e6, c.noise = 0.03;
    c.stop_reason = StopReason::timed_out, c.noisy = true, c.outliers = 2, c.drift = 0.01;
    c.frames_per_sample = 4, c.warmup_batches = 3, c.measuring_s = 1.25, c.warmup_s = 0.5, c.compile_s = 0.125;
    c.cpu_wall_ns = 2e6, c.cpu_time_ns = 1.9e6, c.submit_ns = 3e4, c.cpu_iterations = 7;
    c.ratio = 0.95, c.ratio_low = 0.9, c.ratio_high = 1.01, c.ratio_noise = 0.05;
    c.ratio_log_se = inf, c.ratio_df = 2;  // no spread known: written as null
    c.visits = 3, c.sample_visits = {0, 1, 2}, c.ratio_blocks = {0.9, 1.0}, c.anchor_blocks = {2.0, 2.1}, c.block_visits = {0, 2};
    c.anchor = AnchorRatio{.ratio = 2.05, .low = 2.0, .high = 2.1};
    c.source_hash = "abc", c.aa_copy = true, c.cpu_bound = true;
    c.draws_per_frame = 8;
    c.reference = ReferenceScore{.max_abs = 0.5, .p99_abs = 0.25, .mean_abs = 0.125, .psnr_db = inf};  // a perfect PSNR
    c.pareto = true;
    c.counts = FrameCounts{.vertex_invocations = 10, .fragment_invocations = 20, .clipping_input_primitives = 30,
                           .clipping_output_primitives = 40, .covered_pixels = 50, .light_fragments = 60,
                           .ns_per_fragment = 0.5, .ns_per_fragment_light = 0.25, .overdraw = 1.5};
    c.lights = 4, c.light_culling = LightCulling::budget, c.light_count_in_code = true, c.clock_ticks_per_fragment = 12;
    c.instruction_mix = ProgramMix{.vertex = {1, 2, 3, 4, 5, 6, 7}, .fragment = {8, 9, 10, 11, 12, 13, 14}};
    c.across = {.runs = 4, .ratio = 0.96, .low = 0.93, .high = 0.99, .in_machine_state = true};
    c.reused = true, c.measured_at = "2026-12-24T10:00:00";
    return c;
}

Finding every_finding_field() {
    return {.family = "f", .groups = {"f@s/lights=4"}, .where = "s, lights=4", .against = "f/base", .recommended = "f/v", .why = "fastest",
            .shown_group = "f@s/lights=4", .ratio = 0.95, .ratio_low = 0.9, .ratio_high = inf, .confidence = 0.975, .chosen_among = 2,
            .ratio_min = 0.94, .ratio_max = 0.96, .verdict = "FASTER", .floor = 0.02, .scored = true, .ref_p99_abs = 1e-3,
            .ref_max_abs = 2e-3, .stress = "robust", .stress_case = "grazing", .passed_over = "f/w: SLOWER", .across_runs = 3,
            .across_ratio = 0.97, .across_low = 0.95, .across_high = 0.99, .in_machine_state = true, .same_as = {"f/w"},
            .same_widest = "f/w", .same_ratio = 1.01, .same_low = 0.99, .same_high = 1.02, .same_confidence = 0.95,
            .differing = "f/x UNSURE", .near_floor = true, .settle_visits = 9, .settle_s = 12.5, .settle_member = "f/x",
            .settle = "about 9 visits", .settle_command = "litbench run --visits 9"};
}

RunContext every_context_field() {
    RunContext c{.litbench_version = "1.2.3", .git_commit = "abc-dirty", .library_build_type = "release", .git_dirty = true,
                 .date = "2026-12-24T10:00:00", .gl_vendor = "Mesa", .gl_renderer = "llvmpipe", .gl_version = "4.5 Mesa",
                 .glsl_version = "4.50", .driver = "4.5 Mesa", .egl_platform = "surfaceless", .egl_device = "/dev/dri/x",
                 .software_renderer = true, .light_array_vec4s = 1024, .host_name = "h", .executable = "litbench-x",
                 .cpu_model = "cpu", .num_cpus = 2, .size = "64x48", .shard_source = "--shard"};
    c.settings = RunSettingsRecord{.max_noise = 0.02, .timeout_s = 0.7, .sample_ms = 1, .cpu_min_time_s = 0.05, .min_samples = 10,
                                   .seed = 3, .visits = 3, .filter = "x", .family = "f", .aa = "^f/", .shard = "1/2",
                                   .axes = {"lights=1,4"}, .sets = {"tessellation=8"}, .reference = false, .data = "/data/lit",
                                   .variant_folders = {"/data/more"}, .device = "1"};
    c.machine = {.start = LoadRecord{.load_average = {1, 2, 3}, .cpu_mhz = 2400}, .end = LoadRecord{.load_average = {4, 5, 6}}};
    c.skipped = {{.id = "f/v@s/lights=9999", .reason = "over the light capacity"}};
    c.scene_files = {{"s", "0123"}};
    c.timer = TimerRecord{.mode = TimerMode::wall, .agreement = 0.99, .reason = "software renderer"};
    c.anchor = AnchorRecord{.hash = "a", .median_ns = 5e6, .ci_low_ns = 4.9e6, .ci_high_ns = 5.1e6};
    c.measuring = {{"debug_context", false}}, c.calibration = {{"warnings", json::array()}}, c.accounting = {{"total_s", 1.5}};
    c.history = {{"machine_state", {{"runs", 3}, {"differs", false}}}};
    c.shards = ShardsRecord{.count = 2, .merged = {"1/2"}, .missing = {"2/2"}, .complete = false};
    c.merged_from = {{.source = "a", .shard = "1/2", .gl_renderer = "llvmpipe", .host_name = "h", .timer = c.timer}};
    return c;
}

// Through the file, as a run writes it and a later command reads it.
RunResults through_file(const RunResults& r, const std::string& name) {
    const std::filesystem::path folder = lt::temporary_folder(name);
    write_results_json(folder, r);
    return read_results(folder);
}

std::set<std::string> keys_of(const json& object) {
    std::set<std::string> keys;
    for (const auto& [key, value] : object.items()) keys.insert(key);
    return keys;
}

}  // namespace

TEST(ResultsJson, EveryFieldRoundTripsThroughItsTable) {
    RunResults r{.context = every_context_field(), .cases = {every_case_field()}, .findings = {every_finding_field()}};
    const RunResults back = through_file(r, "every-field");
    EXPECT_TRUE(back.context == r.context) << to_json(back.context).dump(1);
    ASSERT_EQ(back.cases.size(), 1u);
    EXPECT_TRUE(back.cases[0] == r.cases[0]) << case_entry(back.cases[0]).dump(1);
    ASSERT_EQ(back.findings.size(), 1u);
    EXPECT_TRUE(back.findings[0] == r.findings[0]);
    EXPECT_TRUE(std::isinf(back.cases[0].reference->psnr_db) && std::isinf(back.cases[0].ratio_log_se)) << "infinity is written as null";
}

// What the case's entry holds is what its table writes, nothing beside it.
TEST(ResultsJson, ACaseEntryHoldsTheKeysOfItsTableAndNoOther) {
    std::set<std::string> table;
    for (const auto& f : case_fields()) table.insert(f.keys.begin(), f.keys.end());
    EXPECT_EQ(keys_of(case_entry(every_case_field())), table);
}

// An absent value stays absent: no zero stands in for "not measured".
TEST(ResultsJson, AbsentValuesStayAbsent) {
    // Where the driver counts nothing, no count is kept: the counted block is absent as one.
    CaseResult uncounted = every_case_field();
    const CaseResult fresh;
    uncounted.instruction_mix.reset();
    uncounted.anchor.reset();
    uncounted.reference.reset();
    uncounted.across = {};
    uncounted.counts.reset();
    uncounted.lights = 0, uncounted.clock_ticks_per_fragment = 0;  // written with the counts
    uncounted.light_culling = fresh.light_culling, uncounted.light_count_in_code = fresh.light_count_in_code;
    const json entry = case_entry(uncounted);
    for (const char* key : {"instruction_mix", "ref_max_abs", "ref_psnr_db", "anchor_ratio", "anchor_low", "anchor_high", "fragment_invocations", "light_fragments", "across_runs"})
        EXPECT_FALSE(entry.contains(key)) << key;
    RunContext snapshot;  // written while the run goes: no settings, timer or anchor yet
    const json context = to_json(snapshot);
    for (const char* key : {"settings", "timer", "anchor", "shards", "history"}) EXPECT_FALSE(context.contains(key)) << key;
    RunResults r{.context = snapshot, .cases = {uncounted}};
    const RunResults back = through_file(r, "absent");
    EXPECT_FALSE(back.context.settings || back.context.timer || back.context.anchor);
    EXPECT_FALSE(back.cases[0].instruction_mix.has_value());
    EXPECT_TRUE(back.cases[0] == uncounted);
}

// A key the table requires, missing or of the wrong type, is named with its entry.
TEST(ResultsJson, AMalformedFieldIsNamedWithItsEntry) {
    json entry = case_entry(every_case_field());
    entry.erase("variant");
    EXPECT_THROW(
        {
            try {
                case_from(entry, "r.json: benchmarks[3]");
            } catch (const InputError& e) {
                EXPECT_STREQ(e.what(), "r.json: benchmarks[3]: missing key 'variant'");
                throw;
            }
        },
        InputError);
    entry = case_entry(every_case_field());
    entry["outliers"] = -1;
    try {
        case_from(entry, "r.json: benchmarks[3]");
        ADD_FAILURE() << "a negative count was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("r.json: benchmarks[3]: key 'outliers' must be an integer within"), std::string::npos)
            << e.what();
    }
}

TEST(Results, JsonRoundTripsAndMalformedFilesNameTheKey) {
    RunResults r;
    r.context.gl_renderer = "test";
    CaseResult c;
    c.id = "a/b@s/lights=2";
    c.variant = "a/b";
    c.axes = {{"lights", "2"}};
    c.samples_ns = {1, 2, 3};
    c.median_ns = 2;
    c.reference = ReferenceScore{.psnr_db = INFINITY};
    r.cases.push_back(c);
    const RunResults back = from_json(to_json(r), "memory");
    ASSERT_EQ(back.cases.size(), 1u);
    EXPECT_EQ(back.cases[0].id, c.id);
    EXPECT_EQ(back.cases[0].samples_ns, c.samples_ns);
    EXPECT_EQ(back.cases[0].axes, c.axes);
    ASSERT_TRUE(back.cases[0].reference);
    EXPECT_TRUE(std::isinf(back.cases[0].reference->psnr_db));

    auto broken = to_json(r);
    broken["benchmarks"].back().erase("noise");
    try {
        from_json(broken, "broken.json");
        FAIL();
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("broken.json: benchmarks[3]: missing key 'noise'"), std::string::npos) << e.what();
    }
    EXPECT_THROW(from_json(nlohmann::json::array(), "x"), InputError);
}

// results.json says its layout; a file from a newer litbench is refused by
// name, and one from before the version existed still reads.
TEST(Results, ANewerSchemaIsRefusedWithAMessage) {
    RunResults r;
    r.cases.push_back(CaseResult{});
    r.cases[0].id = "a@s";
    nlohmann::json j = to_json(r);
    EXPECT_EQ(j.at("schema_version"), results_schema_version);
    EXPECT_EQ(from_json(j, "r.json").cases.size(), 1u);
    j["schema_version"] = results_schema_version + 1;
    try {
        from_json(j, "r.json");
        FAIL() << "a newer schema was read";
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find(fmt::format("r.json: schema_version {} is newer than this litbench reads ({})",
                                                         results_schema_version + 1, results_schema_version)),
                  std::string::npos)
            << e.what();
    }
    j.erase("schema_version");
    EXPECT_EQ(from_json(j, "old.json").cases.size(), 1u);
    j["schema_version"] = "one";
    EXPECT_THROW(from_json(j, "r.json"), InputError);
}
