#include "view/view_state.hpp"

#include <algorithm>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench::view {
namespace {

std::vector<std::string> applicable_variants(const Catalogue& catalogue, const SceneSpec& scene) {
    std::vector<std::string> ids;
    for (const VariantSpec& v : catalogue.variants())
        if (!why_not_applicable(v, scene)) ids.push_back(v.id);
    return ids;
}

std::size_t wrap(std::size_t index, int step, std::size_t count) {
    const auto n = static_cast<long long>(count);
    return static_cast<std::size_t>(((static_cast<long long>(index) + step) % n + n) % n);
}

std::size_t position_of(const std::vector<std::string>& list, const std::string& item) {
    return static_cast<std::size_t>(std::ranges::find(list, item) - list.begin());
}

// A new scene: its own variant list, its default variant, its own lights and parameters.
void enter_scene(ViewState& state, const Catalogue& catalogue, std::size_t index, const std::string& variant) {
    const SceneSpec scene = catalogue.scene(state.scenes[index]);
    std::vector<std::string> variants = applicable_variants(catalogue, scene);
    const std::string wanted = variant.empty() ? scene.variant : variant;
    if (variants.empty()) throw InputError(fmt::format("no variant applies to scene '{}'", scene.name));
    state.scene = index;
    const std::size_t at = position_of(variants, wanted);
    state.variant = at < variants.size() ? at : 0;
    state.variants = std::move(variants);
    state.light_count.reset();
    state.params.clear();
    state.orbit = 0;
}

}  // namespace

ViewState initial_state(const Catalogue& catalogue, const RenderCase& resolved, const std::string& compare) {
    ViewState state;
    for (const SceneSpec& s : catalogue.scenes()) state.scenes.push_back(s.name);
    // A scene given as a path joins the cycle at the front.
    if (position_of(state.scenes, resolved.scene) == state.scenes.size()) state.scenes.insert(state.scenes.begin(), resolved.scene);
    state.compare = compare;
    state.width = resolved.width;
    state.height = resolved.height;
    enter_scene(state, catalogue, position_of(state.scenes, resolved.scene), resolved.variant);
    state.light_count = resolved.light_count;
    state.params = resolved.params;
    return state;
}

void step_scene(ViewState& state, const Catalogue& catalogue, int step) {
    enter_scene(state, catalogue, wrap(state.scene, step, state.scenes.size()), {});
}

void step_variant(ViewState& state, int step) { state.variant = wrap(state.variant, step, state.variants.size()); }

void step_lights(ViewState& state, const Catalogue& catalogue, int step) {
    const SceneSpec scene = catalogue.scene(state.scenes[state.scene]);
    if (!scene.light_ring)
        throw InputError(fmt::format("scene '{}' has fixed lights: the light count needs a [light_ring]", scene.name));
    const int count = state.light_count.value_or(scene.light_ring->count) + step;
    if (count < 1) throw InputError("at least one ring light");
    state.light_count = count;
}

void step_param(ViewState& state, const Catalogue& catalogue, const std::string& param, int step) {
    const VariantSpec& variant = catalogue.variant(viewed_variant(state));
    const auto it = variant.params.find(param);
    if (it == variant.params.end()) throw InputError(fmt::format("variant '{}' has no {} parameter", variant.id, param));
    const auto set = state.params.find(param);
    const double value = (set != state.params.end() ? set->second : it->second.value) + step;
    if (it->second.outside(value))
        throw InputError(fmt::format("{} stays within {}..{} in variant '{}'", param, it->second.min, it->second.max, variant.id));
    state.params[param] = value;
}

const std::string& viewed_variant(const ViewState& state) { return state.variants[state.variant]; }

const std::string& compared_variant(const ViewState& state) {
    if (!state.compare.empty() && state.compare != viewed_variant(state) &&
        position_of(state.variants, state.compare) < state.variants.size())
        return state.compare;
    return state.variants[wrap(state.variant, 1, state.variants.size())];
}

bool needs_compared(const ViewState& state) {
    return state.difference == Difference::against_compared || (state.split && state.difference == Difference::off);
}

RenderCase case_for(const ViewState& state, const Catalogue& catalogue, const std::string& variant) {
    RenderCase c;
    c.scene = state.scenes[state.scene];
    c.variant = variant;
    c.width = state.width;
    c.height = state.height;
    c.light_count = state.light_count;
    // Overrides reach only the variants that declare them.
    const VariantSpec& spec = catalogue.variant(variant);
    for (const auto& [name, value] : state.params)
        if (spec.params.contains(name)) c.params[name] = value;
    return c;
}

}  // namespace litbench::view
