#pragma once
// What a run ran on and how: results.json's "context", one typed record with
// one field table (run_context.cpp) for writing and reading. The CLI fills it
// in; compare, merge and the history read it through these members. Blocks
// that litbench only shows (how the context measured, the calibration, the
// time accounting) are kept as their owners wrote them; the history's block
// is the history layer's own (history/run_history.hpp).
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "measure/timer_mode.hpp"
#include "sweep/sweep.hpp"

namespace litbench {

struct MachineLoad;

// The machine's load and clock at one moment (core/machine_load.hpp).
struct LoadRecord {
    std::vector<double> load_average;  // 1, 5 and 15 minutes
    std::optional<double> cpu_mhz;     // absent where the kernel does not say
    bool operator==(const LoadRecord&) const = default;
};
struct MachineLoads {
    std::optional<LoadRecord> start, end;
    bool operator==(const MachineLoads&) const = default;
};

// `litbench run`'s settings as it was given them.
struct RunSettingsRecord {
    double max_noise = 0, timeout_s = 0, sample_ms = 0, cpu_min_time_s = 0;
    std::size_t min_samples = 0;
    std::uint32_t seed = 0;
    int visits = 1;
    std::string filter, family, aa, shard = "1/1";
    std::vector<std::string> axes, sets;
    bool reference = true;
    // Where the data and the device came from, for the commands the findings
    // print: --data or $LITBENCH_DATA, absolute (empty: the source tree
    // litbench was built from), the --variants folders, absolute, and --device
    // as given (empty: EGL's first choice).
    std::string data;
    std::vector<std::string> variant_folders;
    std::string device;
    bool operator==(const RunSettingsRecord&) const = default;
};

struct TimerRecord {
    TimerMode mode = TimerMode::wall;
    double agreement = 0;
    std::string reason;
    bool operator==(const TimerRecord&) const = default;
};

// The anchor workload measured in every round (measure/group_sampler.hpp).
struct AnchorRecord {
    std::string hash;
    double median_ns = 0, ci_low_ns = 0, ci_high_ns = 0;
    bool operator==(const AnchorRecord&) const = default;
};

// Written by `litbench merge`.
struct ShardsRecord {
    int count = 0;
    std::vector<std::string> merged, missing;
    bool complete = false;
    bool operator==(const ShardsRecord&) const = default;
};
struct MergedShard {
    std::string source, shard, gl_renderer, host_name;
    std::optional<TimerRecord> timer;
    bool operator==(const MergedShard&) const = default;
};

struct RunContext {
    // The build (core/build_info.hpp); its type from NDEBUG where litbench was compiled.
    std::string litbench_version, git_commit, library_build_type;
    bool git_dirty = false;
    // The device.
    std::string date, gl_vendor, gl_renderer, gl_version, glsl_version, driver, egl_platform, egl_device;
    bool software_renderer = false;
    int light_array_vec4s = 0;  // array-max declares its light array from it: another driver compiles another shader
    // The host.
    std::string host_name, executable = "litbench", cpu_model;
    int num_cpus = 0;
    // The run.
    std::string size, shard_source;
    std::optional<RunSettingsRecord> settings;  // absent in a snapshot written before the run began
    MachineLoads machine;
    std::vector<SkippedCase> skipped;  // over a device's light capacity (sweep.hpp)
    std::map<std::string, std::string> scene_files;  // scene -> hash of its file: compare refuses runs whose scenes differ
    std::optional<TimerRecord> timer;
    std::optional<AnchorRecord> anchor;
    nlohmann::json measuring, calibration, accounting;  // shown, never read back
    nlohmann::json history;                             // bench/history's block
    std::optional<ShardsRecord> shards;
    std::vector<MergedShard> merged_from;
    bool operator==(const RunContext&) const = default;
};

// The build's half of a context: version, commit, build type.
RunContext build_context();
LoadRecord load_record(const MachineLoad& load);

nlohmann::json to_json(const RunContext& context);
RunContext context_from(const nlohmann::json& j, const std::string& where);

// The settings that decide what a measurement means (not which cases it
// measured), with the size: runs compare and share a history only where these agree.
nlohmann::json judging_settings(const RunContext& context);

// The anchor's median over the run; 0 where the run had none.
double anchor_median_ns(const RunContext& context);
// The anchor workload's source hash; "" where none.
std::string anchor_hash(const RunContext& context);
// The history's verdict on the run's machine state ("history"."machine_state",
// history/run_spread.hpp); {} where none.
nlohmann::json recorded_machine_state(const RunContext& context);

}  // namespace litbench
