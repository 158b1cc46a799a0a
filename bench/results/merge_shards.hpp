#pragma once
// Joining the results of one sweep's shards (run --shard i/n on several
// machines) into one run. Only a complete, consistent set merges: every shard
// of one count exactly once, all measured with the same settings, seed,
// litbench version and build, and driver (and device, unless allowed).
#include <string>
#include <vector>

#include "results/run_results.hpp"

namespace litbench {

struct ShardRun {
    std::string source;  // the folder or file it was read from, for messages
    RunResults results;
};

struct MergeRules {
    bool allow_mixed_devices = false;  // different gl_renderer (and driver) strings
    bool allow_partial = false;        // missing shards: merged, and the gap recorded in context.shards
};

// InputError naming the inputs and what differs (a missing or repeated shard,
// different shard counts, a setting, the litbench version, the driver, the
// device, a case in two shards). The merged context is the first input's, with
// settings.shard "merged", merged_from[] per input and shards {count, merged,
// missing, complete}.
RunResults merge_shard_runs(std::vector<ShardRun> runs, const MergeRules& rules);

}  // namespace litbench
