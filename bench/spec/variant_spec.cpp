#include "spec/variant_spec.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/core.h>

#include "core/error.hpp"
#include "core/parse.hpp"
#include "spec/toml_reader.hpp"

namespace litbench {
namespace {

namespace fs = std::filesystem;

struct StorageName {
    LightStorage storage;
    const char* name;
};
constexpr StorageName storage_names[] = {{LightStorage::uniform, "uniform"},
                                         {LightStorage::uniform_array, "uniform_array"},
                                         {LightStorage::ubo, "ubo"},
                                         {LightStorage::ssbo, "ssbo"}};

struct RelationName {
    RelationKind kind;
    const char* name;
};
constexpr RelationName relation_names[] = {{RelationKind::identical, "identical"},
                                           {RelationKind::approximates, "approximates"},
                                           {RelationKind::must_differ, "must_differ"}};

const std::vector<std::string> known_features = {"fog", "light_ring", "spot"};
const std::vector<std::string> known_light_kinds = {"directional", "point", "spot"};
const std::vector<std::string> known_axes = {"lights", "size", "tessellation"};

std::string shader_file(const TableReader& t, std::string_view key, const fs::path& shader_root) {
    const std::string file = t.string(key);
    if (!fs::is_regular_file(shader_root / file))
        t.fail(key, fmt::format("shader file '{}' does not exist under {}", file, shader_root.string()));
    return file;
}

void read_lights(const TableReader& t, VariantSpec& v) {
    const std::string storage = t.string("storage", "uniform");
    const auto it = std::ranges::find_if(storage_names, [&](const StorageName& s) { return storage == s.name; });
    if (it == std::end(storage_names))
        t.fail("storage", fmt::format("unknown light storage '{}'; known: uniform, uniform_array, ubo, ssbo", storage));
    v.storage = it->storage;
    v.lights_name = t.string("name", v.lights_name);
    v.vec4s_per_light = t.integer("vec4s_per_light", v.vec4s_per_light);
    if (v.vec4s_per_light < 1) t.fail("vec4s_per_light", "must be at least 1");
    v.cull_lights = t.string("cull", "");
    if (!v.cull_lights.empty() && v.cull_lights != "budget" && v.cull_lights != "range")
        t.fail("cull", "must be \"budget\" or \"range\"");
    if (!v.cull_lights.empty() && v.storage != LightStorage::ssbo)
        t.fail("cull", "per-draw light lists need storage = \"ssbo\"");
    const std::string space = t.string("space", "eye");
    if (space != "eye" && space != "world") t.fail("space", "must be \"eye\" or \"world\"");
    v.world_space = space == "world";
    if (v.world_space && !v.cull_lights.empty()) t.fail("space", "light culling works on eye-space lights only");
    if (t.has("kinds")) v.light_kinds = t.strings("kinds");
    for (const auto& kind : v.light_kinds)
        if (std::ranges::find(known_light_kinds, kind) == known_light_kinds.end())
            t.fail("kinds", fmt::format("unknown light kind '{}'; known: directional, point, spot", kind));
    t.finish();
}


// [[relation]] kind = "identical", with = ["a/b"], plus optional tolerances.
void read_relations(const TableReader& root, VariantSpec& v) {
    for (const TableReader& t : root.tables("relation")) {
        const std::string kind = t.string("kind");
        const auto it = std::ranges::find_if(relation_names, [&](const RelationName& r) { return kind == r.name; });
        if (it == std::end(relation_names))
            t.fail("kind", fmt::format("unknown relation '{}'; known: identical, approximates, must_differ", kind));
        const std::vector<std::string> others = t.strings("with");
        if (others.empty()) t.fail("with", "names no variant");
        Tolerance tolerance;
        if (const auto tol = t.table("tolerance")) tolerance = read_tolerance(*tol, tolerance);
        for (const auto& other : others)
            v.relations.push_back({it->kind, other, tolerance, t.where("with")});
        t.finish();
    }
}

// Axis values are kept as text (they become --set values); each axis checks its range here.
std::string axis_value(const TableReader& t, const std::map<std::string, VariantParam>& params, const std::string& axis,
                       const toml::node& value) {
    if (axis == "size") {
        const auto text = value.value<std::string>();
        const auto size = value.is_string() ? parse_size(*text) : std::nullopt;
        if (!size || size->first <= 0 || size->second <= 0)
            t.fail_at(value, axis, "size values are strings like \"800x600\" with positive sides");
        return *text;
    }
    if (!(value.is_integer() || value.is_floating_point())) t.fail_at(value, axis, "axis values must be numbers");
    const double number = t.number_at(value, axis);
    const bool integral = axis == "lights" || axis == "tessellation";
    if (integral && (!value.is_integer() || number < (axis == "lights" ? 0 : 1)))
        t.fail_at(value, axis, fmt::format("{} values must be integers of at least {}", axis, axis == "lights" ? 0 : 1));
    if (const auto param = params.find(axis); param != params.end() && param->second.outside(number))
        t.fail_at(value, axis, fmt::format("{} must be within [{}, {}], got {}", axis, param->second.min, param->second.max, number));
    return value.is_integer() ? std::to_string(*value.value<std::int64_t>()) : fmt::format("{}", number);
}

// `name = 4`, or `name = { value = 4, min = 1, max = 256 }`.
VariantParam read_param(const TableReader& t, const std::string& name) {
    VariantParam p;
    const auto bounded = t.node(name).is_table() ? t.table(name) : std::nullopt;
    if (!bounded) {
        p.value = t.number(name);
        return p;
    }
    p.value = bounded->number("value");
    p.min = bounded->number("min", p.min);
    p.max = bounded->number("max", p.max);
    if (p.outside(p.value)) bounded->fail("value", fmt::format("must be within [{}, {}]", p.min, p.max));
    bounded->finish();
    return p;
}

void read_axes(const TableReader& t, VariantSpec& v) {
    for (const std::string& name : t.keys()) {
        const bool is_param = v.params.contains(name);
        if (!is_param && std::ranges::find(known_axes, name) == known_axes.end())
            t.fail(name, fmt::format("unknown axis '{}'; known: lights, size, tessellation, or a key of [params]", name));
        const toml::array* values = t.node(name).as_array();
        if (values == nullptr || values->empty()) t.fail(name, "expected a non-empty array of values");
        auto& out = v.axes[name];
        for (const toml::node& value : *values) out.push_back(axis_value(t, v.params, name, value));
    }
}

}  // namespace

Tolerance read_tolerance(const TableReader& t, Tolerance tolerance) {
    tolerance.max_abs = t.number("max_abs", tolerance.max_abs);
    tolerance.mean_abs = t.number("mean_abs", tolerance.mean_abs);
    tolerance.edge_fraction = t.number("edge_fraction", tolerance.edge_fraction);
    if (tolerance.max_abs < 0 || tolerance.mean_abs < 0 || tolerance.edge_fraction < 0 || tolerance.edge_fraction > 1)
        t.fail("max_abs", "tolerances must be non-negative (edge_fraction at most 1)");
    t.finish();
    return tolerance;
}

const char* to_string(LightStorage storage) {
    for (const auto& s : storage_names)
        if (s.storage == storage) return s.name;
    return "?";
}

const char* to_string(RelationKind kind) {
    for (const auto& r : relation_names)
        if (r.kind == kind) return r.name;
    return "?";
}

VariantSpec load_variant(const fs::path& file, const fs::path& variants_root, const fs::path& shader_root) {
    const toml::table root = TableReader::parse_file(file);
    const TableReader t(root, file);
    VariantSpec v;
    v.file = file;
    v.id = fs::relative(file, variants_root).replace_extension().generic_string();
    v.family = t.string("family");
    v.description = t.string("description", "");
    v.scenes = t.strings("scenes");
    if (v.scenes.empty()) t.fail("scenes", "a variant must name at least one scene it runs on");
    v.vertex = shader_file(t, "vertex", shader_root);
    v.fragment = shader_file(t, "fragment", shader_root);
    if (const auto slots = t.table("slots"))
        for (const std::string& name : slots->keys()) v.slots[name] = shader_file(*slots, name, shader_root);
    if (const auto defines = t.table("defines"))
        for (const std::string& name : defines->keys()) {
            const toml::node& value = defines->node(name);
            std::string text;
            if (value.is_string()) text = *value.value<std::string>();
            else if (value.is_integer()) text = std::to_string(*value.value<std::int64_t>());
            else if (value.is_floating_point()) text = fmt::format("{:.9g}", defines->number_at(value, name));
            else if (value.is_boolean()) text = std::to_string(static_cast<int>(*value.value<bool>()));
            else defines->fail(name, "a define must be a string, number or boolean");
            v.defines.emplace_back(name, text);
        }
    if (const auto lights = t.table("lights")) read_lights(*lights, v);
    v.requires_features = t.strings("requires");
    for (const auto& f : v.requires_features)
        if (std::ranges::find(known_features, f) == known_features.end())
            t.fail("requires", fmt::format("unknown feature '{}'; known: fog, light_ring, spot", f));
    if (const auto params = t.table("params"))
        for (const std::string& name : params->keys()) v.params[name] = read_param(*params, name);
    if (const auto axes = t.table("axes")) read_axes(*axes, v);
    read_relations(t, v);
    v.may_be_blank = t.boolean("may_be_blank", false);
    if (const auto stress = t.table("stress")) {
        v.stress_robust = stress->boolean("robust", false);
        if (const auto tol = stress->table("tolerance")) v.stress_tolerance = read_tolerance(*tol, {});
        stress->finish();
    }
    v.baseline = t.boolean("baseline", false);
    t.finish();
    return v;
}

}  // namespace litbench
