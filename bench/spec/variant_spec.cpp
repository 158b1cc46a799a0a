#include "spec/variant_spec.hpp"

#include <algorithm>
#include <cctype>

#include <fmt/core.h>

#include "core/error.hpp"
#include "core/parse.hpp"
#include "spec/axis.hpp"
#include "spec/toml_reader.hpp"

namespace litbench {
namespace {

namespace fs = std::filesystem;

constexpr NamedValue<LightStorage> storage_names[] = {{LightStorage::uniform, "uniform"},
                                                      {LightStorage::uniform_array, "uniform_array"},
                                                      {LightStorage::ubo, "ubo"},
                                                      {LightStorage::ssbo, "ssbo"}};
constexpr NamedValue<bool> world_space_names[] = {{false, "eye"}, {true, "world"}};
constexpr NamedValue<RelationKind> relation_names[] = {{RelationKind::identical, "identical"},
                                                       {RelationKind::approximates, "approximates"},
                                                       {RelationKind::must_differ, "must_differ"}};

constexpr NamedValue<SceneFeature> feature_names[] = {
    {SceneFeature::fog, "fog"}, {SceneFeature::light_ring, "light_ring"}, {SceneFeature::spot, "spot"}};

std::string shader_file(const TableReader& t, std::string_view key, const fs::path& shader_root) {
    const std::string file = t.string(key);
    if (!fs::is_regular_file(shader_root / file))
        t.fail(key, fmt::format("shader file '{}' does not exist under {}", file, shader_root.string()));
    return file;
}

void read_lights(const TableReader& t, VariantSpec& v) {
    v.storage = t.named("storage", storage_names, "light storage", LightStorage::uniform);
    v.lights_name = t.string("name", v.lights_name);
    v.vec4s_per_light = t.integer("vec4s_per_light", v.vec4s_per_light);
    if (v.vec4s_per_light < 1) t.fail("vec4s_per_light", "must be at least 1");
    v.cull_lights = t.named("cull", light_culling_names, "light culling", LightCulling::none);
    if (v.cull_lights != LightCulling::none && v.storage != LightStorage::ssbo)
        t.fail("cull", "per-draw light lists need storage = \"ssbo\"");
    v.world_space = t.named("space", world_space_names, "light space", false);
    if (v.world_space && v.cull_lights != LightCulling::none) t.fail("space", "light culling works on eye-space lights only");
    v.light_kinds = t.nameds("kinds", light_kind_names, "light kind", v.light_kinds);
    t.finish();
}


// [[relation]] kind = "identical", with = ["a/b"], plus optional tolerances.
void read_relations(const TableReader& root, VariantSpec& v) {
    for (const TableReader& t : root.tables("relation")) {
        const RelationKind kind = t.named("kind", relation_names, "relation");
        const std::vector<std::string> others = t.strings("with");
        if (others.empty()) t.fail("with", "names no variant");
        Tolerance tolerance;
        if (const auto tol = t.table("tolerance")) tolerance = read_tolerance(*tol, tolerance);
        for (const auto& other : others)
            v.relations.push_back({kind, other, tolerance, t.where("with")});
        t.finish();
    }
}

// Axis values are kept as text (they become --set values); each axis checks its range here.
std::string axis_value(const TableReader& t, const std::map<std::string, VariantParam>& params, const std::string& axis,
                       const toml::node& value) {
    const std::optional<BuiltinAxis> builtin = builtin_axis(axis);
    if (builtin == BuiltinAxis::size) {
        const auto text = value.value<std::string>();
        const auto size = value.is_string() ? parse_size(*text) : std::nullopt;
        if (!size)
            t.fail_at(value, axis, "size values are strings like \"800x600\" with positive sides");
        return *text;
    }
    if (!(value.is_integer() || value.is_floating_point())) t.fail_at(value, axis, "axis values must be numbers");
    const double number = t.number_at(value, axis);
    if (builtin) {  // lights or tessellation
        const int least = builtin == BuiltinAxis::lights ? 0 : 1;
        if (!value.is_integer() || number < least)
            t.fail_at(value, axis, fmt::format("{} values must be integers of at least {}", axis, least));
    }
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
        if (!is_param && !builtin_axis(name))
            t.fail(name, fmt::format("unknown axis '{}'; known: {}, or a key of [params]", name, names_of(builtin_axis_names)));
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

const char* to_string(LightStorage storage) { return name_of(storage_names, storage); }

const char* to_string(RelationKind kind) { return name_of(relation_names, kind); }

const char* to_string(SceneFeature feature) { return name_of(feature_names, feature); }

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
    v.requires_features = t.nameds("requires", feature_names, "feature");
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
