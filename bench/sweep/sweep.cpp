#include "sweep/sweep.hpp"

#include <algorithm>
#include <regex>

#include <fmt/core.h>

#include "core/error.hpp"
#include "core/filter_pattern.hpp"
#include "core/parse.hpp"
#include "draw/light_upload.hpp"
#include "spec/axis.hpp"

namespace litbench {
namespace {

using AxisValues = std::map<std::string, std::vector<std::string>>;

bool axis_applies(const std::string& axis, const VariantSpec& v, const SceneSpec& scene) {
    if (const std::optional<BuiltinAxis> builtin = builtin_axis(axis))
        return builtin != BuiltinAxis::lights || scene.light_ring.has_value();
    return v.params.contains(axis);
}

bool declared_anywhere(const Catalogue& catalogue, const std::string& axis) {
    return std::ranges::any_of(catalogue.variants(), [&](const VariantSpec& v) { return v.axes.contains(axis); });
}

// The variant's own axes; --axis replaces the values of variants that declare
// the axis (or, for an axis no variant declares, such as size, adds it to
// every case it applies to); --set fixes one value wherever it applies.
AxisValues axes_for(const Catalogue& catalogue, const VariantSpec& v, const SceneSpec& scene, const SweepOptions& o) {
    AxisValues axes;
    for (const auto& [name, values] : v.axes)
        if (axis_applies(name, v, scene)) axes[name] = values;
    for (const auto& [name, values] : o.axes)
        if (axis_applies(name, v, scene) && (v.axes.contains(name) || !declared_anywhere(catalogue, name))) axes[name] = values;
    for (const auto& [name, value] : o.sets)
        if (axis_applies(name, v, scene)) axes[name] = {value};
    return axes;
}

std::vector<std::map<std::string, std::string>> cartesian(const AxisValues& axes) {
    std::vector<std::map<std::string, std::string>> points{{}};
    for (const auto& [name, values] : axes) {
        std::vector<std::map<std::string, std::string>> next;
        for (const auto& point : points)
            for (const auto& value : values) {
                auto p = point;
                p[name] = value;
                next.push_back(std::move(p));
            }
        points = std::move(next);
    }
    return points;
}

std::string axes_suffix(const std::map<std::string, std::string>& point) {
    std::string s;
    for (const auto& [name, value] : point) s += "/" + name + "=" + value;
    return s;
}

RenderCase request_for(const VariantSpec& v, const std::string& scene, const std::map<std::string, std::string>& point,
                       const SweepOptions& o) {
    RenderCase c{.scene = scene, .variant = v.id, .width = o.width, .height = o.height};
    for (const auto& [name, value] : point) apply_axis_value(c, name, value, "axis " + name);
    return c;
}

void check_known_axes(const Catalogue& catalogue, const SweepOptions& o) {
    const auto known = [&](const std::string& name) {
        if (builtin_axis(name)) return true;
        return std::ranges::any_of(catalogue.variants(), [&](const VariantSpec& v) { return v.params.contains(name); });
    };
    const auto unknown = [](const char* option, const std::string& name) {
        return InputError(fmt::format("{} {}: unknown axis; known: {}, or a variant parameter", option, name, names_of(builtin_axis_names)));
    };
    for (const auto& [name, values] : o.axes)
        if (!known(name)) throw unknown("--axis", name);
    for (const auto& [name, value] : o.sets)
        if (!known(name)) throw unknown("--set", name);
}

}  // namespace

void apply_axis_value(RenderCase& c, const std::string& name, const std::string& value, const std::string& what) {
    const std::optional<BuiltinAxis> builtin = builtin_axis(name);
    if (!builtin) {
        c.params[name] = parse_number(what, value);
        return;
    }
    switch (*builtin) {
        case BuiltinAxis::lights: c.light_count = parse_integer(what, value); return;
        case BuiltinAxis::tessellation: c.tessellation = parse_integer(what, value); return;
        case BuiltinAxis::size: {
            const auto size = parse_size(value);
            if (!size) throw InputError(fmt::format("{}: '{}' is not WIDTHxHEIGHT with positive sides", what, value));
            std::tie(c.width, c.height) = *size;
            return;
        }
    }
}

Sweep expand_sweep(const Catalogue& catalogue, const GlLimits& limits, const SweepOptions& o) {
    check_known_axes(catalogue, o);
    const std::regex filter = filter_pattern("--filter", o.filter);
    Sweep sweep;
    for (const VariantSpec& v : catalogue.variants())
        for (const std::string& scene_name : v.scenes) {
            if (!o.family.empty() && v.family != o.family) continue;
            const SceneSpec scene = catalogue.scene(scene_name);
            for (const auto& point : cartesian(axes_for(catalogue, v, scene, o))) {
                SweepCase c;
                c.variant = &v;
                c.axes = point;
                c.id = v.id + "@" + scene_name + axes_suffix(point);
                c.group = v.family + "@" + scene_name + axes_suffix(point);
                // Shards split by group, so a comparison group is always sampled interleaved on one machine.
                if (!std::regex_search(c.id, filter) || !in_shard(o.shard, c.group)) continue;
                c.request = request_for(v, scene_name, point, o);
                if (c.request.light_count) {
                    const int capacity = light_capacity(v, limits);
                    if (*c.request.light_count > capacity) {
                        sweep.skipped.push_back({c.id, fmt::format("{} lights exceed the {} storage's capacity of {} on this device",
                                                                   *c.request.light_count, to_string(v.storage), capacity)});
                        continue;
                    }
                }
                sweep.cases.push_back(std::move(c));
            }
        }
    std::ranges::sort(sweep.cases, [](const SweepCase& a, const SweepCase& b) { return std::tie(a.group, a.id) < std::tie(b.group, b.id); });
    return sweep;
}

std::string baseline_of(const std::vector<const SweepCase*>& group) {
    for (const SweepCase* c : group)
        if (c->variant->baseline) return c->id;
    return group.empty() ? std::string() : group.front()->id;
}

}  // namespace litbench
