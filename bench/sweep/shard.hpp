#pragma once
// Splitting a sweep's cases over several machines or CI jobs. A case belongs
// to a shard by a hash of its id, not by its position in the sweep, so adding
// or removing a case never moves the others: results of unchanged cases stay
// comparable shard by shard.
#include <functional>
#include <optional>
#include <string>

namespace litbench {

// index is 0-based: 0 <= index < count.
struct Shard {
    int index = 0;
    int count = 1;
};

// "i/n" with a 1-based i, 1 <= i <= n, as in CI matrices ("1/4" .. "4/4");
// "2/4" is Shard{.index = 1, .count = 4}. Digits only: no sign, no spaces.
// InputError naming the text otherwise.
Shard parse_shard(const std::string& text);

// Shard{1, 4} -> "2/4": parse_shard's form, as results record it.
std::string to_string(const Shard& shard);

// An environment variable's value, or nothing when unset: std::getenv in the
// CLI, a map in the tests.
using Environment = std::function<std::optional<std::string>(const std::string& name)>;

struct ScheduledShard {
    Shard shard;
    std::string source;  // where it came from: "--shard 2/4", "GitLab CI_NODE_INDEX=2 CI_NODE_TOTAL=4", ...
};

// parse_shard's "i/n", or "auto" / "auto/N" read from the scheduler's variables
// (docs/fleets.md): GitLab CI_NODE_INDEX (1-based) and CI_NODE_TOTAL; Slurm
// SLURM_ARRAY_TASK_ID counted from SLURM_ARRAY_TASK_MIN in steps of
// SLURM_ARRAY_TASK_STEP, SLURM_ARRAY_TASK_COUNT; Kubernetes Indexed Jobs
// JOB_COMPLETION_INDEX (0-based), whose count only "auto/N" gives. N, when
// given, must match the scheduler's count. InputError naming the variables
// when none or several schedulers' are set, or their values do not fit.
ScheduledShard resolve_shard(const std::string& text, const Environment& environment);

// fnv1a_64(case_id) % count == index.
bool in_shard(const Shard& shard, const std::string& case_id);

}  // namespace litbench
