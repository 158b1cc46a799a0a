#include "results/merge_shards.hpp"

#include <map>
#include <set>

#include <fmt/format.h>

#include "core/error.hpp"
#include "sweep/shard.hpp"

namespace litbench {
namespace {

using nlohmann::json;

std::string shown(const json& value) { return value.is_null() ? "nothing" : value.dump(); }

Shard shard_of(const ShardRun& run) {
    if (!run.results.context.settings)
        throw InputError(fmt::format("{}: context.settings has no shard (was it written by litbench run?)", run.source));
    try {
        return parse_shard(run.results.context.settings->shard);
    } catch (const InputError& e) {
        throw InputError(fmt::format("{}: context.settings.{}", run.source, e.what()));
    }
}

void require_same(const ShardRun& first, const ShardRun& other, const std::string& key, const json& a, const json& b,
                  const std::string& hint) {
    if (a != b)
        throw InputError(fmt::format("{} and {} differ in {}: {} against {}{}", first.source, other.source, key, shown(a), shown(b), hint));
}

// Every shard must share what was built and what it ran on (the device
// unless allowed), and every setting but the shard.
using ContextText = std::pair<const char*, std::string RunContext::*>;
const ContextText build_keys[] = {{"litbench_version", &RunContext::litbench_version}, {"git_commit", &RunContext::git_commit},
                                  {"size", &RunContext::size}};
const ContextText device_keys[] = {{"gl_renderer", &RunContext::gl_renderer}, {"gl_version", &RunContext::gl_version},
                                   {"driver", &RunContext::driver}};

void require_consistent(const ShardRun& first, const ShardRun& other, const MergeRules& rules) {
    const RunContext &a = first.results.context, &b = other.results.context;
    for (const auto& [key, member] : build_keys) require_same(first, other, fmt::format("context.{}", key), a.*member, b.*member, "");
    if (!rules.allow_mixed_devices)
        for (const auto& [key, member] : device_keys)
            require_same(first, other, fmt::format("context.{}", key), a.*member, b.*member, "; pass --allow-mixed-devices to merge anyway");
    json settings_a = to_json(a).value("settings", json::object()), settings_b = to_json(b).value("settings", json::object());
    settings_a.erase("shard");
    settings_b.erase("shard");
    std::set<std::string> keys;
    for (const auto& [key, value] : settings_a.items()) keys.insert(key);
    for (const auto& [key, value] : settings_b.items()) keys.insert(key);
    for (const std::string& key : keys)
        require_same(first, other, "context.settings." + key, settings_a.value(key, json()), settings_b.value(key, json()), "");
}

}  // namespace

RunResults merge_shard_runs(std::vector<ShardRun> runs, const MergeRules& rules) {
    if (runs.empty()) throw InputError("merge: no inputs");
    std::map<int, std::string> seen;  // 0-based shard index -> source
    const int count = shard_of(runs.front()).count;
    for (const ShardRun& run : runs) {
        const Shard shard = shard_of(run);
        if (shard.count != count)
            throw InputError(fmt::format("{} is shard {} and {} is shard {}: different shard counts", runs.front().source,
                                         to_string(shard_of(runs.front())), run.source, to_string(shard)));
        if (const auto [at, fresh] = seen.emplace(shard.index, run.source); !fresh)
            throw InputError(fmt::format("{} and {} are both shard {}", at->second, run.source, to_string(shard)));
        require_consistent(runs.front(), run, rules);
    }
    ShardsRecord shards{.count = count};
    for (int index = 0; index < count; ++index)
        (seen.contains(index) ? shards.merged : shards.missing).push_back(to_string({.index = index, .count = count}));
    shards.complete = shards.missing.empty();
    if (!shards.complete && !rules.allow_partial)
        throw InputError(fmt::format("shard{} {} of {} missing: give every shard, or pass --allow-partial to merge what is here",
                                     shards.missing.size() > 1 ? "s" : "", fmt::join(shards.missing, ", "), count));

    RunResults merged;
    merged.context = runs.front().results.context;
    merged.context.settings->shard = "merged";
    merged.context.shards = shards;
    merged.context.merged_from.clear();
    std::map<std::string, std::string> owner;  // case id -> source
    for (ShardRun& run : runs) {
        const RunContext& c = run.results.context;
        merged.context.merged_from.push_back(
            {.source = run.source, .shard = c.settings->shard, .gl_renderer = c.gl_renderer, .host_name = c.host_name, .timer = c.timer});
        for (CaseResult& r : run.results.cases) {
            if (const auto [at, fresh] = owner.emplace(r.id, run.source); !fresh)
                throw InputError(fmt::format("{} and {} both hold benchmark '{}'", at->second, run.source, r.id));
            merged.cases.push_back(std::move(r));
        }
    }
    merged.analysis = analyse_run(merged);
    return merged;
}

}  // namespace litbench
