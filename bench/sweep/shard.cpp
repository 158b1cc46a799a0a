#include "sweep/shard.hpp"

#include <cassert>
#include <charconv>
#include <optional>
#include <vector>

#include <fmt/core.h>

#include "core/error.hpp"
#include "core/hash.hpp"

namespace litbench {
namespace {

// from_chars alone would accept "-1" and stop quietly at trailing junk.
std::optional<int> parse_count(std::string_view digits) {
    if (digits.empty() || digits.front() < '0' || digits.front() > '9') {
        return std::nullopt;
    }
    int value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size()) {
        return std::nullopt;
    }
    return value;
}

int variable(const Environment& environment, const std::string& name) {
    const auto value = environment(name);
    const auto number = value ? parse_count(*value) : std::nullopt;
    if (!number) throw InputError(fmt::format("--shard auto: {}='{}' is not a whole number", name, value.value_or("")));
    return *number;
}

// One scheduler's view: 0-based index, count (0: the scheduler gives none), and how it was read.
struct SchedulerShard {
    int index, count;
    std::string source;
};

SchedulerShard gitlab(const Environment& env) {
    const int index = variable(env, "CI_NODE_INDEX"), total = variable(env, "CI_NODE_TOTAL");
    if (index < 1 || index > total)
        throw InputError(fmt::format("--shard auto: CI_NODE_INDEX={} is outside 1..CI_NODE_TOTAL={} (GitLab counts from 1)", index, total));
    return {index - 1, total, fmt::format("GitLab CI_NODE_INDEX={} CI_NODE_TOTAL={}", index, total)};
}

// Slurm numbers array tasks as --array lists them (0-7, 1-8, 1-15:2), so the
// index is the task's position in that range.
SchedulerShard slurm(const Environment& env) {
    const int id = variable(env, "SLURM_ARRAY_TASK_ID"), count = variable(env, "SLURM_ARRAY_TASK_COUNT");
    const int min = env("SLURM_ARRAY_TASK_MIN") ? variable(env, "SLURM_ARRAY_TASK_MIN") : 0;
    const int step = env("SLURM_ARRAY_TASK_STEP") ? variable(env, "SLURM_ARRAY_TASK_STEP") : 1;
    const std::string source = fmt::format("Slurm SLURM_ARRAY_TASK_ID={} SLURM_ARRAY_TASK_MIN={} SLURM_ARRAY_TASK_STEP={} SLURM_ARRAY_TASK_COUNT={}",
                                           id, min, step, count);
    if (step < 1 || id < min || (id - min) % step != 0 || (id - min) / step >= count)
        throw InputError(fmt::format("--shard auto: {}: the task is not one of COUNT tasks from MIN in steps of STEP "
                                     "(submit the array as one range, e.g. --array=0-{})", source, count - 1));
    return {(id - min) / step, count, source};
}

SchedulerShard kubernetes(const Environment& env) {
    const int index = variable(env, "JOB_COMPLETION_INDEX");
    return {index, 0, fmt::format("Kubernetes JOB_COMPLETION_INDEX={}", index)};
}

}  // namespace

std::string to_string(const Shard& shard) { return fmt::format("{}/{}", shard.index + 1, shard.count); }

ScheduledShard resolve_shard(const std::string& text, const Environment& environment) {
    if (text != "auto" && !text.starts_with("auto/")) return {parse_shard(text), "--shard " + text};
    std::optional<int> asked;
    if (text != "auto") {
        asked = parse_count(std::string_view(text).substr(5));
        if (!asked || *asked < 1) throw InputError(fmt::format("shard '{}': expected auto or auto/N with N at least 1", text));
    }
    const struct {
        const char* variable;
        SchedulerShard (*read)(const Environment&);
    } schedulers[] = {{"CI_NODE_INDEX", gitlab}, {"SLURM_ARRAY_TASK_ID", slurm}, {"JOB_COMPLETION_INDEX", kubernetes}};
    std::vector<SchedulerShard> found;
    for (const auto& s : schedulers)
        if (environment(s.variable)) found.push_back(s.read(environment));
    if (found.empty())
        throw InputError("--shard auto: no scheduler's variables are set (GitLab CI_NODE_INDEX/CI_NODE_TOTAL, Slurm "
                         "SLURM_ARRAY_TASK_ID/SLURM_ARRAY_TASK_COUNT, Kubernetes JOB_COMPLETION_INDEX); give --shard i/n");
    if (found.size() > 1)
        throw InputError(fmt::format("--shard auto: more than one scheduler's variables are set ({}; {}); give --shard i/n",
                                     found[0].source, found[1].source));
    SchedulerShard s = found.front();
    if (s.count == 0) {
        if (!asked) throw InputError(fmt::format("--shard auto: {} gives no shard count; pass it as --shard auto/N", s.source));
        s.count = *asked;
        if (s.index >= s.count) throw InputError(fmt::format("--shard {}: {} is outside 0..{} (it counts from 0)", text, s.source, s.count - 1));
    } else if (asked && *asked != s.count) {
        throw InputError(fmt::format("--shard {}: {} says {} shards", text, s.source, s.count));
    }
    return {{.index = s.index, .count = s.count}, s.source};
}

Shard parse_shard(const std::string& text) {
    const std::string where = "shard '" + text + "': ";
    const auto slash = text.find('/');
    if (slash == std::string::npos) {
        throw InputError(where + "expected i/n, such as 1/4");
    }
    const auto index = parse_count(std::string_view(text).substr(0, slash));
    const auto count = parse_count(std::string_view(text).substr(slash + 1));
    if (!index || !count) {
        throw InputError(where + "expected i/n with whole numbers, such as 1/4");
    }
    if (*count < 1) {
        throw InputError(where + "the shard count must be at least 1");
    }
    if (*index < 1 || *index > *count) {
        throw InputError(where + "the shard number must be from 1 to " + std::to_string(*count) +
                         " (shards count from 1)");
    }
    return Shard{.index = *index - 1, .count = *count};
}

bool in_shard(const Shard& shard, const std::string& case_id) {
    assert(shard.count >= 1 && shard.index >= 0 && shard.index < shard.count);
    return fnv1a_64(case_id) % static_cast<std::uint64_t>(shard.count) == static_cast<std::uint64_t>(shard.index);
}

}  // namespace litbench
