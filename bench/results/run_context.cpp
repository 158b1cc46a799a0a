#include "results/run_context.hpp"

#include "core/build_info.hpp"
#include "core/machine_load.hpp"
#include "results/json_fields.hpp"

namespace litbench {

using json_fields::field;
using json_fields::Fields;
using json_fields::named_field;
using json_fields::Presence;
using nlohmann::json;

Fields<LoadRecord> fields_of(std::type_identity<LoadRecord>) {
    return {field("load_average", &LoadRecord::load_average, Presence::since), field("cpu_mhz", &LoadRecord::cpu_mhz)};
}
Fields<MachineLoads> fields_of(std::type_identity<MachineLoads>) {
    return {field("start", &MachineLoads::start), field("end", &MachineLoads::end)};
}
// Every setting may be absent: each was added in its own version of litbench.
Fields<RunSettingsRecord> fields_of(std::type_identity<RunSettingsRecord>) {
    using S = RunSettingsRecord;
    const auto since = Presence::since;
    return {field("max_noise", &S::max_noise, since), field("min_samples", &S::min_samples, since),
            field("timeout_s", &S::timeout_s, since), field("sample_ms", &S::sample_ms, since),
            field("cpu_min_time_s", &S::cpu_min_time_s, since), field("seed", &S::seed, since), field("filter", &S::filter, since),
            field("family", &S::family, since), field("visits", &S::visits, since), field("aa", &S::aa, since),
            field("axes", &S::axes, since), field("sets", &S::sets, since), field("shard", &S::shard, since),
            field("reference", &S::reference, since), field("data", &S::data, since),
            field("variant_folders", &S::variant_folders, since), field("device", &S::device, since)};
}
Fields<TimerRecord> fields_of(std::type_identity<TimerRecord>) {
    return {named_field("mode", &TimerRecord::mode, timer_mode_names), field("agreement", &TimerRecord::agreement, Presence::since),
            field("reason", &TimerRecord::reason, Presence::since)};
}
Fields<AnchorRecord> fields_of(std::type_identity<AnchorRecord>) {
    const auto since = Presence::since;
    return {field("hash", &AnchorRecord::hash, since), field("median_ns", &AnchorRecord::median_ns),
            field("ci_low_ns", &AnchorRecord::ci_low_ns, since), field("ci_high_ns", &AnchorRecord::ci_high_ns, since)};
}
Fields<SkippedCase> fields_of(std::type_identity<SkippedCase>) {
    return {field("id", &SkippedCase::id), field("reason", &SkippedCase::reason)};
}
Fields<ShardsRecord> fields_of(std::type_identity<ShardsRecord>) {
    return {field("count", &ShardsRecord::count), field("merged", &ShardsRecord::merged), field("missing", &ShardsRecord::missing),
            field("complete", &ShardsRecord::complete)};
}
Fields<MergedShard> fields_of(std::type_identity<MergedShard>) {
    const auto since = Presence::since;
    return {field("source", &MergedShard::source), field("shard", &MergedShard::shard), field("gl_renderer", &MergedShard::gl_renderer, since),
            field("host_name", &MergedShard::host_name, since), field("timer", &MergedShard::timer)};
}

namespace {

// Every key may be absent: a snapshot written while the run goes, a test's
// hand-made context, a file of another tool that kept Google Benchmark's
// context only. What a reader needs and lacks, it reports itself.
Fields<RunContext> context_fields() {
    using C = RunContext;
    const auto since = Presence::since;
    return {field("litbench_version", &C::litbench_version, since), field("git_commit", &C::git_commit, since),
            field("git_dirty", &C::git_dirty, since), field("library_build_type", &C::library_build_type, since),
            field("date", &C::date, since), field("gl_vendor", &C::gl_vendor, since),
            field("gl_renderer", &C::gl_renderer, since), field("gl_version", &C::gl_version, since),
            field("glsl_version", &C::glsl_version, since), field("driver", &C::driver, since),
            field("egl_platform", &C::egl_platform, since), field("egl_device", &C::egl_device, since),
            field("software_renderer", &C::software_renderer, since), field("light_array_vec4s", &C::light_array_vec4s, since),
            field("host_name", &C::host_name, since), field("executable", &C::executable, since),
            field("cpu_model", &C::cpu_model, since), field("num_cpus", &C::num_cpus, since), field("size", &C::size, since),
            field("shard_source", &C::shard_source, since), field("settings", &C::settings),
            field("machine", &C::machine, since), field("skipped", &C::skipped, since),
            field("scene_files", &C::scene_files, since), field("timer", &C::timer), field("anchor", &C::anchor),
            field("measuring", &C::measuring, since), field("calibration", &C::calibration, since),
            field("accounting", &C::accounting, since), field("history", &C::history, since), field("shards", &C::shards),
            field("merged_from", &C::merged_from, since)};
}

const Fields<RunContext>& the_context_fields() {
    static const Fields<RunContext> fields = context_fields();
    return fields;
}

// The settings that choose what is measured rather than how (a data folder's
// shaders and scenes are told apart by their hashes, not by where they lie;
// a device by its name in the context).
const char* const selecting_settings[] = {"filter", "family", "shard", "axes", "sets", "aa", "data", "variant_folders", "device"};

}  // namespace

RunContext build_context() {
    const BuildInfo b = build_info();
    RunContext c;
    c.litbench_version = b.version, c.git_commit = b.git_commit, c.git_dirty = b.git_dirty;
#ifdef NDEBUG
    c.library_build_type = "release";
#else
    c.library_build_type = "debug";
#endif
    return c;
}

LoadRecord load_record(const MachineLoad& load) {
    return {.load_average = {load.load_1min, load.load_5min, load.load_15min}, .cpu_mhz = load.cpu_mhz};
}

json to_json(const RunContext& context) {
    json j = json_fields::write_fields(context, the_context_fields());
    // A block nobody filled in is left out, as before it had an owner.
    for (const char* key : {"measuring", "calibration", "accounting", "history"})
        if (j.at(key).is_null()) j.erase(key);
    return j;
}

RunContext context_from(const json& j, const std::string& where) {
    RunContext c;
    json_fields::read_fields(c, j, the_context_fields(), where);
    return c;
}

json judging_settings(const RunContext& context) {
    json out = context.settings ? json_fields::Coder<RunSettingsRecord>::write(*context.settings) : json::object();
    for (const char* key : selecting_settings) out.erase(key);
    if (!context.size.empty()) out["size"] = context.size;
    return out;
}

double anchor_median_ns(const RunContext& context) { return context.anchor ? context.anchor->median_ns : 0.0; }

std::string anchor_hash(const RunContext& context) { return context.anchor ? context.anchor->hash : ""; }

json recorded_machine_state(const RunContext& context) {
    const json& history = context.history;
    const json state = history.is_object() ? history.value("machine_state", json::object()) : json::object();
    return state.is_object() ? state : json::object();
}

}  // namespace litbench
