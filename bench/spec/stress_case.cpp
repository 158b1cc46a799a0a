#include "spec/stress_case.hpp"

#include <algorithm>
#include <tuple>

#include <fmt/core.h>

#include "core/error.hpp"
#include "core/parse.hpp"
#include "spec/toml_reader.hpp"

namespace litbench {
namespace {

void merge_into(toml::table& base, toml::table& overrides);

// Moved, not copied: toml++ keeps a node's source position only on a move,
// and errors in an override must name the stress file's line.
void assign(toml::table& base, const toml::key& key, toml::node& value) {
    value.visit([&](auto& node) { base.insert_or_assign(key.str(), std::move(node)); });
}

// [[light]] entries merge one by one, in order; extra entries are appended.
void merge_arrays(toml::array& base, toml::array& overrides) {
    for (std::size_t i = 0; i < overrides.size(); ++i) {
        toml::table* override_table = overrides.get(i)->as_table();
        if (i < base.size() && base.get(i)->is_table()) merge_into(*base.get(i)->as_table(), *override_table);
        else base.push_back(std::move(*override_table));
    }
}

// Tables merge key by key, arrays of tables entry by entry, anything else
// (including an empty array: `light = []` removes every light) replaces.
void merge_into(toml::table& base, toml::table& overrides) {
    for (auto&& [key, value] : overrides) {
        toml::node* target = base.get(key.str());
        if (target && target->is_table() && value.is_table()) merge_into(*target->as_table(), *value.as_table());
        else if (target && target->is_array_of_tables() && value.is_array_of_tables())
            merge_arrays(*target->as_array(), *value.as_array());
        else assign(base, key, value);
    }
}

toml::table* scene_keys(const TableReader& t, toml::table& root, std::string_view key) {
    if (!t.has(key)) return nullptr;
    const toml::node& node = t.node(key);
    if (!node.is_table()) t.fail_at(node, key, "expected a table of scene keys");
    return root.get_as<toml::table>(key);
}

// Variants the case makes a claim about: each must exist and be able to draw
// the case, or the claim could never be judged.
std::vector<std::string> variant_ids(const TableReader& t, std::string_view key, const Catalogue& catalogue, const SceneSpec& scene) {
    std::vector<std::string> ids = t.strings(key);
    for (const std::string& id : ids) {
        const auto v = std::ranges::find_if(catalogue.variants(), [&](const VariantSpec& v) { return v.id == id; });
        if (v == catalogue.variants().end()) t.fail(key, fmt::format("names variant '{}', which does not exist", id));
        if (const auto why = why_not_applicable(*v, scene)) t.fail(key, *why);
    }
    return ids;
}

const SceneSpec& base_scene(const TableReader& t, const Catalogue& catalogue) {
    const std::string name = t.string("scene");
    const auto it = std::ranges::find_if(catalogue.scenes(), [&](const SceneSpec& s) { return s.name == name; });
    if (it == catalogue.scenes().end()) t.fail("scene", fmt::format("unknown scene '{}'; a stress case builds on a shipped scene", name));
    return *it;
}

// A parameter no variant declares is a typo: it would silently change nothing.
std::map<std::string, double> read_params(const TableReader& t, const Catalogue& catalogue) {
    std::map<std::string, double> params;
    for (const std::string& name : t.keys()) {
        if (std::ranges::none_of(catalogue.variants(), [&](const VariantSpec& v) { return v.params.contains(name); }))
            t.fail(name, "no variant declares this parameter");
        params[name] = t.number(name);
    }
    return params;
}

void read_size(const TableReader& t, StressCase& c) {
    if (!t.has("size")) return;
    const auto size = parse_size(t.string("size"));
    if (!size) t.fail("size", "expected \"WIDTHxHEIGHT\" with positive sides");
    std::tie(c.width, c.height) = *size;
}

// light_count's one value so far: each variant at its own light capacity.
enum class LightCountRule { at_capacity };
constexpr NamedValue<LightCountRule> light_count_names[] = {{LightCountRule::at_capacity, "max"}};

void read_light_count(const TableReader& t, StressCase& c) {
    if (!t.has("light_count")) return;
    t.named("light_count", light_count_names, "light count");
    c.max_light_count = t.integer("max_light_count");
    if (*c.max_light_count < 1) t.fail("max_light_count", "must be at least 1");
    if (!c.scene.light_ring) t.fail("light_count", "needs a scene with a [light_ring]");
}

}  // namespace

StressCase load_stress_case(const std::filesystem::path& file, const Catalogue& catalogue) {
    toml::table root = TableReader::parse_file(file);
    const TableReader t(root, file);
    StressCase c;
    c.name = file.stem().string();
    c.file = file;
    c.description = t.string("description");
    const SceneSpec& base = base_scene(t, catalogue);
    c.base_scene = base.name;
    toml::table merged = TableReader::parse_file(base.file);
    // Both are validated by the scene reader below, key by key, against the merged table.
    if (toml::table* overrides = scene_keys(t, root, "overrides")) merge_into(merged, *overrides);
    if (toml::table* replacements = scene_keys(t, root, "replace"))
        for (auto&& [key, value] : *replacements) assign(merged, key, value);
    c.scene = load_scene(merged, base.file);
    // Its own identity: reference caches key on the scene file.
    c.scene.name = c.base_scene + "+" + c.name;
    c.scene.file = file;
    read_size(t, c);
    read_light_count(t, c);
    if (const auto params = t.table("params")) c.params = read_params(*params, catalogue);
    if (const auto tolerance = t.table("tolerance")) c.tolerance = read_tolerance(*tolerance, c.tolerance);
    c.catches = variant_ids(t, "catches", catalogue, c.scene);
    c.holds = variant_ids(t, "holds", catalogue, c.scene);
    t.finish();
    return c;
}

std::vector<StressCase> load_stress_cases(const DataPaths& paths, const Catalogue& catalogue) {
    std::vector<StressCase> cases;
    for (const auto& file : toml_files(paths.stress_cases())) cases.push_back(load_stress_case(file, catalogue));
    return cases;
}

}  // namespace litbench
