#include <set>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "results/run_results.hpp"

namespace litbench::cli {

Command add_merge(CLI::App& app, const CommonOptions&) {
    auto* sub = app.add_subcommand("merge", "join the results of sweep shards into one results folder");
    struct Options {
        std::vector<std::string> inputs;
        std::string out;
        bool allow_mixed = false;
    };
    auto o = std::make_shared<Options>();
    sub->add_option("INPUTS", o->inputs, "results folders or results.json files")->required()->expected(1, -1);
    sub->add_option("-o,--out", o->out, "merged results folder")->required();
    sub->add_flag("--allow-mixed-devices", o->allow_mixed, "merge runs from different GL renderers");
    return {sub, [o] {
                RunResults merged;
                std::set<std::string> ids;
                std::string renderer;
                for (const auto& input : o->inputs) {
                    RunResults part = read_results(input);
                    const std::string r = part.context.value("gl_renderer", "");
                    if (renderer.empty()) {
                        renderer = r;
                        merged.context = part.context;
                        merged.context["merged_from"] = nlohmann::json::array();
                    } else if (r != renderer && !o->allow_mixed) {
                        throw InputError(fmt::format("{}: measured on '{}', the first input on '{}'; pass --allow-mixed-devices to merge anyway",
                                                     input, r, renderer));
                    }
                    merged.context["merged_from"].push_back({{"source", input}, {"gl_renderer", r}, {"shard", part.context["settings"].value("shard", "")}});
                    for (auto& c : part.cases) {
                        if (!ids.insert(c.id).second) throw InputError(fmt::format("{}: benchmark '{}' is in more than one input", input, c.id));
                        merged.cases.push_back(std::move(c));
                    }
                }
                write_results(o->out, merged);
                fmt::print("merged {} benchmarks from {} inputs into {}\n", merged.cases.size(), o->inputs.size(), o->out);
                return 0;
            }};
}

}  // namespace litbench::cli
