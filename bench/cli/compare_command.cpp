#include <fmt/core.h>

#include "cli/commands.hpp"
#include "cli/table.hpp"
#include "core/error.hpp"
#include "results/compare_runs.hpp"

namespace litbench::cli {

Command add_compare(CLI::App& app, const CommonOptions&) {
    auto* sub = app.add_subcommand("compare", "compare two runs benchmark by benchmark; exit 1 when anything is SLOWER");
    struct Options {
        std::string before, after;
        CompareSettings settings;
    };
    auto o = std::make_shared<Options>();
    sub->add_option("BEFORE", o->before, "results folder or results.json")->required();
    sub->add_option("AFTER", o->after, "results folder or results.json")->required();
    sub->add_option("--floor", o->settings.effect_floor, "smallest relative change worth a verdict")->capture_default_str();
    sub->add_option("--alpha", o->settings.alpha, "significance level of the rank test")->capture_default_str();
    return {sub, [o] {
                const RunResults before = read_results(o->before), after = read_results(o->after);
                if (before.context.value("gl_renderer", "") != after.context.value("gl_renderer", ""))
                    fmt::print(stderr, "note: the runs come from different devices ({} vs {})\n", before.context.value("gl_renderer", "?"),
                               after.context.value("gl_renderer", "?"));
                const RunComparison cmp = compare_runs(before, after, o->settings);
                if (cmp.common.empty()) throw InputError("the two runs share no benchmark");
                Table table({"benchmark", "before ms", "after ms", "ratio", "95% CI", "U-test p", "verdict"});
                bool slower = false;
                for (const auto& c : cmp.common) {
                    table.add({c.id, fmt::format("{:.3f}", c.before_ns * 1e-6), fmt::format("{:.3f}", c.after_ns * 1e-6),
                               fmt::format("{:.3f}", c.ratio.value), fmt::format("[{:.3f}, {:.3f}]", c.ratio.ci.low, c.ratio.ci.high),
                               fmt::format("{:.3g}", c.test.p_value), to_string(c.verdict)});
                    slower |= c.verdict == Verdict::slower;
                }
                table.print();
                for (const auto& id : cmp.only_before) fmt::print("only in {}: {}\n", o->before, id);
                for (const auto& id : cmp.only_after) fmt::print("only in {}: {}\n", o->after, id);
                return slower ? 1 : 0;
            }};
}

}  // namespace litbench::cli
