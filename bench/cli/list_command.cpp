#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/table.hpp"
#include "core/error.hpp"
#include "draw/variant_mix.hpp"
#include "spec/catalogue.hpp"

namespace litbench::cli {
namespace {

nlohmann::json params_json(const VariantSpec& v) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [name, p] : v.params) j[name] = {{"value", p.value}, {"min", p.min}, {"max", p.max}};
    return j;
}

nlohmann::json light_kind_names_of(const VariantSpec& v) {
    nlohmann::json j = nlohmann::json::array();
    for (const LightKind kind : v.light_kinds) j.push_back(to_string(kind));
    return j;
}

nlohmann::json variant_json(const VariantSpec& v, const Catalogue& catalogue, const DataPaths& paths, InstructionMixes& mixes) {
    nlohmann::json j = {{"id", v.id},           {"family", v.family},          {"description", v.description},
                        {"file", v.file.string()}, {"scenes", v.scenes},          {"vertex", v.vertex},
                        {"fragment", v.fragment}, {"slots", v.slots},            {"storage", to_string(v.storage)},
                        {"params", params_json(v)},    {"axes", v.axes},              {"light_kinds", light_kind_names_of(v)}};
    j["relations"] = nlohmann::json::array();
    for (const auto& r : v.relations)
        j["relations"].push_back({{"kind", to_string(r.kind)},
                                  {"with", r.other},
                                  {"max_abs", r.tolerance.max_abs},
                                  {"mean_abs", r.tolerance.mean_abs},
                                  {"edge_fraction", r.tolerance.edge_fraction}});
    j["instruction_mix"] = to_json(variant_mix(mixes, catalogue, paths, v));
    j["skipped"] = nlohmann::json::object();
    for (const SceneSpec& s : catalogue.scenes())
        if (const auto why = why_not_applicable(v, s)) j["skipped"][s.name] = *why;
    return j;
}

// A terminal's 100 columns: the id, whether it is its family's baseline, and
// as much of its description as fits; --json has scenes, axes and relations.
void print_table(const std::vector<const VariantSpec*>& shown) {
    Table table({"variant", "baseline", "description"});
    for (const auto* v : shown) table.add({v->id, v->baseline ? "yes" : "", v->description});
    table.print(100);
}

}  // namespace

Command add_list(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("list", "show the variant catalogue");
    auto family = std::make_shared<std::string>();
    auto json = std::make_shared<bool>(false);
    sub->add_option("--family", *family, "only this family");
    sub->add_flag("--json", *json, "print JSON");
    return {sub, [&common, family, json] {
                const Catalogue catalogue = load_catalogue(common);
                check_family(catalogue, *family);
                const auto families = catalogue.families();
                std::vector<const VariantSpec*> shown;
                for (const auto& v : catalogue.variants())
                    if (family->empty() || v.family == *family) shown.push_back(&v);
                if (*json) {
                    nlohmann::json j = {{"families", families}, {"variants", nlohmann::json::array()}};
                    InstructionMixes mixes;
                    const DataPaths paths = data_paths(common.data_root);
                    for (const auto* v : shown) j["variants"].push_back(variant_json(*v, catalogue, paths, mixes));
                    fmt::print("{}\n", j.dump(2));
                    return 0;
                }
                print_table(shown);
                if (family->empty()) fmt::print("{} variants in {} families", shown.size(), families.size());
                else fmt::print("{} variants in family {}", shown.size(), *family);
                fmt::print("; `litbench list --json` adds scenes, axes and relations\n");
                return 0;
            }};
}

}  // namespace litbench::cli
