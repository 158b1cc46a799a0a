#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "cli/table.hpp"
#include "core/error.hpp"
#include "draw/variant_mix.hpp"
#include "spec/catalogue.hpp"

namespace litbench::cli {
namespace {

std::string axes_text(const VariantSpec& v) {
    std::vector<std::string> parts;
    for (const auto& [name, values] : v.axes) parts.push_back(fmt::format("{}={}", name, fmt::join(values, ",")));
    return parts.empty() ? "-" : fmt::format("{}", fmt::join(parts, " "));
}

std::string relations_text(const VariantSpec& v) {
    std::vector<std::string> parts;
    for (const auto& r : v.relations) parts.push_back(fmt::format("{} {}", to_string(r.kind), r.other));
    return parts.empty() ? "-" : fmt::format("{}", fmt::join(parts, "; "));
}

nlohmann::json params_json(const VariantSpec& v) {
    nlohmann::json j = nlohmann::json::object();
    for (const auto& [name, p] : v.params) j[name] = {{"value", p.value}, {"min", p.min}, {"max", p.max}};
    return j;
}

nlohmann::json variant_json(const VariantSpec& v, const Catalogue& catalogue, const DataPaths& paths, InstructionMixes& mixes) {
    nlohmann::json j = {{"id", v.id},           {"family", v.family},          {"description", v.description},
                        {"file", v.file.string()}, {"scenes", v.scenes},          {"vertex", v.vertex},
                        {"fragment", v.fragment}, {"slots", v.slots},            {"storage", to_string(v.storage)},
                        {"params", params_json(v)},    {"axes", v.axes},              {"light_kinds", v.light_kinds}};
    j["relations"] = nlohmann::json::array();
    for (const auto& r : v.relations)
        j["relations"].push_back({{"kind", to_string(r.kind)},
                                  {"with", r.other},
                                  {"max_abs", r.tolerance.max_abs},
                                  {"mean_abs", r.tolerance.mean_abs},
                                  {"edge_fraction", r.tolerance.edge_fraction}});
    const auto mix = variant_mix(mixes, catalogue, paths, v);
    j["instruction_mix"] = mix ? to_json(*mix) : nlohmann::json(nullptr);
    j["skipped"] = nlohmann::json::object();
    for (const SceneSpec& s : catalogue.scenes())
        if (const auto why = why_not_applicable(v, s)) j["skipped"][s.name] = *why;
    return j;
}

void print_table(const std::vector<const VariantSpec*>& shown) {
    Table table({"variant", "family", "scenes", "axes", "relations"});
    for (const auto* v : shown) table.add({v->id, v->family, fmt::format("{}", fmt::join(v->scenes, ",")), axes_text(*v), relations_text(*v)});
    table.print();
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
                const auto families = catalogue.families();
                if (!family->empty() && std::ranges::find(families, *family) == families.end())
                    throw InputError(fmt::format("unknown family '{}'; families: {}", *family, fmt::join(families, ", ")));
                std::vector<const VariantSpec*> shown;
                for (const auto& v : catalogue.variants())
                    if (family->empty() || v.family == *family) shown.push_back(&v);
                if (*json) {
                    nlohmann::json j = {{"families", families}, {"variants", nlohmann::json::array()}};
                    const OfflineTools tools = OfflineTools::found_at_build();
                    if (const auto why = tools.unavailable()) {
                        j["instruction_mix_unavailable"] = *why;
                        fmt::print(stderr, "{}\n", *why);
                    }
                    InstructionMixes mixes(tools);
                    const DataPaths paths = data_paths(common.data_root);
                    for (const auto* v : shown) j["variants"].push_back(variant_json(*v, catalogue, paths, mixes));
                    fmt::print("{}\n", j.dump(2));
                    return 0;
                }
                print_table(shown);
                fmt::print("{} variants in {} families\n", shown.size(), families.size());
                return 0;
            }};
}

}  // namespace litbench::cli
