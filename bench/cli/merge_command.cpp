// `litbench merge SHARD... -o OUT`: one run from a sweep's shards, refused
// unless they form one complete, consistent set (results/merge_shards.hpp).
#include <fmt/format.h>

#include "cli/commands.hpp"
#include "core/folder_lock.hpp"
#include "results/merge_shards.hpp"

namespace litbench::cli {

Command add_merge(CLI::App& app, const CommonOptions&) {
    auto* sub = app.add_subcommand("merge", "join the results of a sweep's shards into one results folder");
    struct Options {
        std::vector<std::string> inputs;
        std::string out;
        bool wait = false;
        MergeRules rules;
        std::string history = default_history_file;
    };
    auto o = std::make_shared<Options>();
    sub->add_option("INPUTS", o->inputs, "results folders or results.json files, one per shard")->required()->expected(1, -1);
    sub->add_option("-o,--out", o->out, "merged results folder")->required();
    sub->add_flag("--wait", o->wait, "wait for another litbench writing into --out, instead of exiting");
    sub->add_flag("--allow-mixed-devices", o->rules.allow_mixed_devices, "merge shards measured on different GL renderers or drivers");
    sub->add_flag("--allow-partial", o->rules.allow_partial,
                  "merge although shards are missing; the merged context.shards lists the missing ones");
    add_history_option(sub, o->history, "to add each shard's run to (once: a shard that ran with it is there already)");
    return {sub, [o] {
                std::vector<ShardRun> runs;
                for (const auto& input : o->inputs) runs.push_back({input, read_results(input)});
                const RunResults merged = merge_shard_runs(runs, o->rules);  // refused before anything is stored
                const FileLock folder_lock = lock_results_folder(o->out, o->wait);
                std::exception_ptr history_failure;
                std::size_t stored = 0;
                unless_history_failed(history_failure, [&] {
                    if (o->history.empty()) return;
                    HistoryStore history(o->history);
                    for (const ShardRun& shard : runs) stored += history.append(shard.results, shard.source);
                });
                write_results(o->out, merged);
                if (history_failure) std::rethrow_exception(history_failure);
                if (!o->history.empty()) fmt::print("history: {} of {} shards' runs added to {}\n", stored, o->inputs.size(), o->history);
                const ShardsRecord& shards = *merged.context.shards;
                fmt::print("merged {} benchmarks from {} of {} shards into {}\n", merged.cases.size(), o->inputs.size(), shards.count,
                           o->out);
                if (!shards.complete)
                    fmt::print("partial: shards {} are missing (recorded in context.shards.missing)\n", fmt::join(shards.missing, ", "));
                return 0;
            }};
}

}  // namespace litbench::cli
