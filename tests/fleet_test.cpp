// Fleets: --shard auto from each scheduler's variables, merge refusing shard
// sets that are not one complete, consistent sweep, run --list, and the
// documented GitHub Actions matrix and Slurm array (docs/fleets/).
#include <fstream>
#include <map>
#include <regex>
#include <set>
#include <sstream>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "results/merge_shards.hpp"
#include "sweep/shard.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

Environment environment(std::map<std::string, std::string> variables) {
    return [variables](const std::string& name) -> std::optional<std::string> {
        const auto at = variables.find(name);
        return at == variables.end() ? std::nullopt : std::optional(at->second);
    };
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no error)";
}

std::string read_text(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
}

const fs::path small_run = fs::path(LITBENCH_TEST_DATA) / "small-run";

// The checked-in run cut into `count` shards as run --shard would: by group hash.
std::vector<ShardRun> shards_of_small_run(int count) {
    const RunResults whole = read_results(small_run);
    std::vector<ShardRun> shards;
    for (int index = 0; index < count; ++index) {
        ShardRun s{fmt::format("shard-{}", index + 1), {whole.context, {}}};
        s.results.context.settings->shard = to_string({.index = index, .count = count});
        for (const CaseResult& c : whole.cases)
            if (in_shard({.index = index, .count = count}, c.group)) s.results.cases.push_back(c);
        shards.push_back(std::move(s));
    }
    return shards;
}

}  // namespace

TEST(ShardAuto, GitLabCountsFromOne) {
    const auto s = resolve_shard("auto", environment({{"CI_NODE_INDEX", "2"}, {"CI_NODE_TOTAL", "4"}}));
    EXPECT_EQ(s.shard.index, 1);
    EXPECT_EQ(s.shard.count, 4);
    EXPECT_NE(s.source.find("CI_NODE_INDEX=2"), std::string::npos) << s.source;
    EXPECT_NE(error_of([] { resolve_shard("auto", environment({{"CI_NODE_INDEX", "0"}, {"CI_NODE_TOTAL", "4"}})); }).find("counts from 1"),
              std::string::npos);
    EXPECT_NE(error_of([] { resolve_shard("auto/3", environment({{"CI_NODE_INDEX", "1"}, {"CI_NODE_TOTAL", "4"}})); }).find("says 4 shards"),
              std::string::npos);
}

TEST(ShardAuto, SlurmIndexFollowsTheArrayRange) {
    // --array=0-3, --array=1-4 and --array=1-7:2 all give shards 1/4 .. 4/4.
    const struct {
        int min, step;
    } arrays[] = {{0, 1}, {1, 1}, {1, 2}};
    for (const auto& a : arrays) {
        std::set<int> indices;
        for (int task = 0; task < 4; ++task) {
            const int id = a.min + task * a.step;
            const auto s = resolve_shard("auto", environment({{"SLURM_ARRAY_TASK_ID", std::to_string(id)},
                                                              {"SLURM_ARRAY_TASK_MIN", std::to_string(a.min)},
                                                              {"SLURM_ARRAY_TASK_STEP", std::to_string(a.step)},
                                                              {"SLURM_ARRAY_TASK_COUNT", "4"}}));
            EXPECT_EQ(s.shard.count, 4);
            indices.insert(s.shard.index);
        }
        EXPECT_EQ(indices, (std::set<int>{0, 1, 2, 3})) << "min " << a.min << " step " << a.step;
    }
    const std::string off_step = error_of([] {
        resolve_shard("auto", environment({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "1"}, {"SLURM_ARRAY_TASK_STEP", "2"},
                                           {"SLURM_ARRAY_TASK_COUNT", "4"}}));
    });
    EXPECT_NE(off_step.find("SLURM_ARRAY_TASK_ID=2"), std::string::npos) << off_step;
}

TEST(ShardAuto, KubernetesCountsFromZeroAndNeedsTheCount) {
    const auto s = resolve_shard("auto/8", environment({{"JOB_COMPLETION_INDEX", "0"}}));
    EXPECT_EQ(s.shard.index, 0);
    EXPECT_EQ(s.shard.count, 8);
    EXPECT_EQ(resolve_shard("auto/8", environment({{"JOB_COMPLETION_INDEX", "7"}})).shard.index, 7);
    EXPECT_NE(error_of([] { resolve_shard("auto", environment({{"JOB_COMPLETION_INDEX", "3"}})); }).find("--shard auto/N"), std::string::npos);
    EXPECT_NE(error_of([] { resolve_shard("auto/8", environment({{"JOB_COMPLETION_INDEX", "8"}})); }).find("outside 0..7"), std::string::npos);
}

TEST(ShardAuto, NoneOrSeveralSchedulersIsAnError) {
    EXPECT_NE(error_of([] { resolve_shard("auto", environment({})); }).find("no scheduler"), std::string::npos);
    EXPECT_NE(error_of([] {
                  resolve_shard("auto/4", environment({{"CI_NODE_INDEX", "1"}, {"CI_NODE_TOTAL", "4"}, {"JOB_COMPLETION_INDEX", "0"}}));
              }).find("more than one"),
              std::string::npos);
    EXPECT_NE(error_of([] { resolve_shard("auto", environment({{"CI_NODE_INDEX", "x"}, {"CI_NODE_TOTAL", "4"}})); }).find("CI_NODE_INDEX='x'"),
              std::string::npos);
    EXPECT_EQ(resolve_shard("3/5", environment({{"CI_NODE_INDEX", "1"}})).shard.index, 2) << "an explicit i/n ignores the environment";
}

TEST(Merge, CompleteConsistentSetMerges) {
    const RunResults whole = read_results(small_run);
    const RunResults merged = merge_shard_runs(shards_of_small_run(3), {});
    EXPECT_EQ(merged.cases.size(), whole.cases.size());
    ASSERT_TRUE(merged.context.shards);
    EXPECT_TRUE(merged.context.shards->complete);
    EXPECT_TRUE(merged.context.shards->missing.empty());
    EXPECT_EQ(merged.context.merged_from.size(), 3u);
}

TEST(Merge, RefusesEachKindOfInconsistentSet) {
    const auto refused = [](std::vector<ShardRun> shards) { return error_of([&] { merge_shard_runs(std::move(shards), {}); }); };
    auto missing = shards_of_small_run(3);
    missing.erase(missing.begin() + 1);
    EXPECT_NE(refused(missing).find("shard 2/3 of 3 missing"), std::string::npos) << refused(missing);

    auto repeated = shards_of_small_run(3);
    repeated.push_back(repeated[0]);
    repeated.back().source = "again";
    EXPECT_NE(refused(repeated).find("shard-1 and again are both shard 1/3"), std::string::npos) << refused(repeated);

    auto counts = shards_of_small_run(2);
    counts.push_back(shards_of_small_run(3)[2]);
    EXPECT_NE(refused(counts).find("different shard counts"), std::string::npos) << refused(counts);

    const struct {
        const char* pointer;
        nlohmann::json value;
        const char* says;
    } differences[] = {
        {"/settings/seed", 2, "context.settings.seed: 1 against 2"},
        {"/settings/max_noise", 0.5, "context.settings.max_noise"},
        {"/litbench_version", "9.9.9", "context.litbench_version"},
        {"/gl_version", "4.6 NVIDIA 550.54", "context.gl_version"},
        {"/gl_renderer", "NVIDIA H100", "--allow-mixed-devices"},
    };
    for (const auto& d : differences) {
        auto shards = shards_of_small_run(2);
        // Changed in its JSON, where a shard written elsewhere would differ.
        nlohmann::json context = to_json(shards[1].results.context);
        context[nlohmann::json::json_pointer(d.pointer)] = d.value;
        shards[1].results.context = context_from(context, "shard-2");
        const std::string message = refused(shards);
        EXPECT_NE(message.find(d.says), std::string::npos) << d.pointer << ": " << message;
        EXPECT_NE(message.find("shard-1 and shard-2 differ"), std::string::npos) << message;
    }
    auto overlapping = shards_of_small_run(2);
    overlapping[1].results.cases.push_back(overlapping[0].results.cases.front());
    EXPECT_NE(refused(overlapping).find("both hold benchmark"), std::string::npos) << refused(overlapping);
}

TEST(Merge, AllowPartialRecordsTheGap) {
    auto shards = shards_of_small_run(4);
    shards.erase(shards.begin() + 2);
    const RunResults merged = merge_shard_runs(shards, {.allow_partial = true});
    ASSERT_TRUE(merged.context.shards);
    EXPECT_FALSE(merged.context.shards->complete);
    EXPECT_EQ(merged.context.shards->missing, std::vector<std::string>({"3/4"}));
    EXPECT_EQ(merged.context.shards->merged, std::vector<std::string>({"1/4", "2/4", "4/4"}));
}

// The CLI: exit 2 naming the gap; --allow-partial writes it and says so.
TEST(Merge, CommandExitsTwoOnAMissingShardAndStatesThePartialMerge) {
    const fs::path folder = lt::temporary_folder("merge-cli");
    std::string inputs;
    for (const ShardRun& s : shards_of_small_run(3)) {
        if (s.source == "shard-2") continue;
        write_results(folder / s.source, s.results);
        inputs += " " + (folder / s.source).string();
    }
    const auto refused = lt::run_litbench("merge" + inputs + " -o " + (folder / "all").string());
    EXPECT_EQ(refused.exit_code, 2) << refused.output;
    EXPECT_NE(refused.output.find("shard 2/3 of 3 missing"), std::string::npos) << refused.output;
    EXPECT_FALSE(fs::exists(folder / "all" / "results.json"));
    const auto partial = lt::run_litbench("merge --allow-partial" + inputs + " -o " + (folder / "all").string());
    ASSERT_EQ(partial.exit_code, 0) << partial.output;
    EXPECT_NE(partial.output.find("partial"), std::string::npos) << partial.output;
    EXPECT_EQ(read_results(folder / "all").context.shards.value_or(ShardsRecord{}).missing, std::vector<std::string>({"2/3"}));
}

TEST(Merge, StoresEachShardsRunInTheHistoryOnce) {
    const fs::path folder = lt::temporary_folder("merge-history");
    const std::string history = " --history " + (folder / "h.sqlite").string();
    std::string inputs;
    for (const ShardRun& s : shards_of_small_run(3)) {
        write_results(folder / s.source, s.results);
        inputs += " " + (folder / s.source).string();
    }
    const auto merged = lt::run_litbench("merge" + inputs + " -o " + (folder / "all").string() + history);
    ASSERT_EQ(merged.exit_code, 0) << merged.output;
    EXPECT_NE(merged.output.find("history: 3 of 3 shards' runs added"), std::string::npos) << merged.output;
    const auto again = lt::run_litbench("merge" + inputs + " -o " + (folder / "again").string() + history);
    EXPECT_NE(again.output.find("history: 0 of 3 shards' runs added"), std::string::npos) << again.output;
    EXPECT_EQ(nlohmann::json::parse(lt::run_litbench("history list --json" + history).output).size(), 3u);
}

// run --list: no context is made, and the shards of a sweep split it exactly.
TEST(RunList, ShardsPartitionTheListedSweep) {
    // The case ids, without the count line that follows them (it has spaces, ids have none).
    const auto ids = [](const std::string& args, const std::string& env = {}, const std::string& filter = "'^(multilight|spot)/'") {
        const auto r = lt::run_litbench("run --list --filter " + filter + " " + args, env);
        EXPECT_EQ(r.exit_code, 0) << r.output;
        std::set<std::string> lines;
        std::istringstream in(r.output);
        for (std::string line; std::getline(in, line);)
            if (line.find(' ') == std::string::npos) lines.insert(line);
        return lines;
    };
    const auto all = ids("");
    EXPECT_GT(all.size(), 10u);
    EXPECT_TRUE(all.contains("multilight/ssbo@multilight/lights=8")) << *all.begin();
    std::set<std::string> joined;
    for (int i = 1; i <= 3; ++i) {
        const auto part = ids(fmt::format("--shard {}/3", i));
        for (const auto& id : part) EXPECT_TRUE(joined.insert(id).second) << id << " in two shards";
        EXPECT_EQ(ids("--shard auto", fmt::format("CI_NODE_INDEX={} CI_NODE_TOTAL=3", i)), part) << "GitLab's shard " << i;
    }
    EXPECT_EQ(joined, all);
    EXPECT_EQ(ids("--axis 'lights[pow2]=[0:3]'", {}, "'^multilight/ubo@'"),
              (std::set<std::string>{"multilight/ubo@multilight/lights=1", "multilight/ubo@multilight/lights=2",
                                      "multilight/ubo@multilight/lights=4", "multilight/ubo@multilight/lights=8"}));
}

// The documented workflow's matrix is every shard of its count once, its run
// line uses the matrix value, and its merge names every shard's folder.
TEST(FleetDocs, GitHubActionsMatrixCoversEveryShardAndMergesThem) {
    const std::string yml = read_text(fs::path(LITBENCH_DATA_DIR) / "docs/fleets/github-actions.yml");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(yml, m, std::regex(R"(shard: \[([0-9, ]+)\])"))) << yml;
    std::set<int> shards;
    std::istringstream list(std::regex_replace(std::string(m[1]), std::regex(","), " "));
    for (int i; list >> i;) EXPECT_TRUE(shards.insert(i).second) << "shard " << i << " twice";
    ASSERT_TRUE(std::regex_search(yml, m, std::regex(R"(--shard \$\{\{ matrix\.shard \}\}/([0-9]+))"))) << yml;
    const int count = std::stoi(m[1]);
    std::set<int> expected;
    for (int i = 1; i <= count; ++i) expected.insert(i);
    EXPECT_EQ(shards, expected);
    for (int i = 1; i <= count; ++i) EXPECT_TRUE(parse_shard(fmt::format("{}/{}", i, count)).index == i - 1);
    ASSERT_TRUE(std::regex_search(yml, m, std::regex(R"(litbench merge ([^\n]*) -o)"))) << yml;
    for (int i = 1; i <= count; ++i) EXPECT_NE(std::string(m[1]).find(fmt::format("results/shard-{}", i)), std::string::npos) << m[1];
}

// The documented Slurm array: every task id it creates resolves, through
// --shard auto, to a different shard, together all of them.
TEST(FleetDocs, SlurmArrayTasksAreEveryShardOnce) {
    const std::string script = read_text(fs::path(LITBENCH_DATA_DIR) / "docs/fleets/slurm-array.sh");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(script, m, std::regex(R"(#SBATCH --array=([0-9]+)-([0-9]+)\n)"))) << script;
    const int min = std::stoi(m[1]), max = std::stoi(m[2]), count = max - min + 1;
    EXPECT_NE(script.find("--shard auto "), std::string::npos);
    std::set<int> indices;
    for (int id = min; id <= max; ++id) {
        const auto s = resolve_shard("auto", environment({{"SLURM_ARRAY_TASK_ID", std::to_string(id)},
                                                          {"SLURM_ARRAY_TASK_MIN", std::to_string(min)},
                                                          {"SLURM_ARRAY_TASK_COUNT", std::to_string(count)}}));
        EXPECT_EQ(s.shard.count, count);
        indices.insert(s.shard.index);
    }
    EXPECT_EQ(static_cast<int>(indices.size()), count);
    EXPECT_NE(script.find("litbench merge $out/shard-* -o"), std::string::npos) << "the merge takes every task's folder";
    EXPECT_NE(script.find("afterok:$SLURM_ARRAY_JOB_ID"), std::string::npos) << "and waits for all of them to succeed";
}
