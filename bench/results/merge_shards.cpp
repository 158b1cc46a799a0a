#include "results/merge_shards.hpp"

#include <map>
#include <set>

#include <fmt/format.h>

#include "core/error.hpp"
#include "sweep/shard.hpp"

namespace litbench {
namespace {

using nlohmann::json;

// Context keys every shard must share: what was built, and what it ran on.
const char* const build_keys[] = {"litbench_version", "git_commit", "size"};
const char* const device_keys[] = {"gl_renderer", "gl_version", "driver"};

std::string shown(const json& value) { return value.is_null() ? "nothing" : value.dump(); }

Shard shard_of(const ShardRun& run) {
    const json& settings = run.results.context.value("settings", json::object());
    if (!settings.contains("shard") || !settings["shard"].is_string())
        throw InputError(fmt::format("{}: context.settings has no shard (was it written by litbench run?)", run.source));
    try {
        return parse_shard(settings["shard"].get<std::string>());
    } catch (const InputError& e) {
        throw InputError(fmt::format("{}: context.settings.{}", run.source, e.what()));
    }
}

void require_same(const ShardRun& first, const ShardRun& other, const std::string& key, const json& a, const json& b,
                  const std::string& hint) {
    if (a != b)
        throw InputError(fmt::format("{} and {} differ in {}: {} against {}{}", first.source, other.source, key, shown(a), shown(b), hint));
}

void require_consistent(const ShardRun& first, const ShardRun& other, const MergeRules& rules) {
    const json& a = first.results.context;
    const json& b = other.results.context;
    for (const char* key : build_keys) require_same(first, other, fmt::format("context.{}", key), a.value(key, json()), b.value(key, json()), "");
    if (!rules.allow_mixed_devices)
        for (const char* key : device_keys)
            require_same(first, other, fmt::format("context.{}", key), a.value(key, json()), b.value(key, json()),
                         "; pass --allow-mixed-devices to merge anyway");
    json settings_a = a.value("settings", json::object()), settings_b = b.value("settings", json::object());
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
    json missing = json::array(), merged_shards = json::array();
    for (int index = 0; index < count; ++index)
        (seen.contains(index) ? merged_shards : missing).push_back(to_string({.index = index, .count = count}));
    if (!missing.empty() && !rules.allow_partial)
        throw InputError(fmt::format("shard{} {} of {} missing: give every shard, or pass --allow-partial to merge what is here",
                                     missing.size() > 1 ? "s" : "", fmt::join(missing.get<std::vector<std::string>>(), ", "), count));

    RunResults merged;
    merged.context = runs.front().results.context;
    merged.context["settings"]["shard"] = "merged";
    merged.context["shards"] = {{"count", count}, {"merged", merged_shards}, {"missing", missing}, {"complete", missing.empty()}};
    merged.context["merged_from"] = json::array();
    std::map<std::string, std::string> owner;  // case id -> source
    for (ShardRun& run : runs) {
        const json& c = run.results.context;
        merged.context["merged_from"].push_back({{"source", run.source},
                                                 {"shard", c["settings"].value("shard", "")},
                                                 {"gl_renderer", c.value("gl_renderer", "")},
                                                 {"host_name", c.value("host_name", "")},
                                                 {"timer", c.value("timer", json())}});
        for (CaseResult& r : run.results.cases) {
            if (const auto [at, fresh] = owner.emplace(r.id, run.source); !fresh)
                throw InputError(fmt::format("{} and {} both hold benchmark '{}'", at->second, run.source, r.id));
            merged.cases.push_back(std::move(r));
        }
    }
    return merged;
}

}  // namespace litbench
