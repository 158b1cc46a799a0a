#include "view/keys.hpp"

#include <algorithm>

#include <GLFW/glfw3.h>
#include <fmt/core.h>

namespace litbench::view {
namespace {

// The parameter [ and ] step: the band count of the toon models. Variants
// without it say so instead.
constexpr const char* stepped_param = "toon_levels";

Difference next(Difference d) {
    switch (d) {
        case Difference::off: return Difference::against_compared;
        case Difference::against_compared: return Difference::against_reference;
        case Difference::against_reference: return Difference::off;
    }
    return Difference::off;
}

bool matches(const KeyChord& chord, int key, int mods) {
    if (chord.key != key) return false;
    const bool shifted = (mods & GLFW_MOD_SHIFT) != 0;
    return chord.shift == Shift::any || (chord.shift == Shift::on) == shifted;
}

}  // namespace

const std::vector<KeyBinding>& key_bindings() {
    using S = ViewState;
    using C = Catalogue;
    static const std::vector<KeyBinding> table = {
        {"Tab, N", {{GLFW_KEY_TAB, Shift::off}, {GLFW_KEY_N}}, "next variant for this scene",
         [](S& s, const C&) { step_variant(s, +1); }},
        {"Shift+Tab, P", {{GLFW_KEY_TAB, Shift::on}, {GLFW_KEY_P}}, "previous variant",
         [](S& s, const C&) { step_variant(s, -1); }},
        {"S, Page Down", {{GLFW_KEY_S, Shift::off}, {GLFW_KEY_PAGE_DOWN}}, "next scene (with its default variant)",
         [](S& s, const C& c) { step_scene(s, c, +1); }},
        {"Shift+S, Page Up", {{GLFW_KEY_S, Shift::on}, {GLFW_KEY_PAGE_UP}}, "previous scene",
         [](S& s, const C& c) { step_scene(s, c, -1); }},
        {"C", {{GLFW_KEY_C}}, "split screen: V left, W right (W: --compare, else the next variant)",
         [](S& s, const C&) { s.split = !s.split; }},
        {"D", {{GLFW_KEY_D}}, "difference view: off, |V - W|, |V - float64 reference|",
         [](S& s, const C&) { s.difference = next(s.difference); }},
        {"Up", {{GLFW_KEY_UP}}, "difference amplification x2", [](S& s, const C&) { s.amplification *= 2; }},
        {"Down", {{GLFW_KEY_DOWN}}, "difference amplification /2", [](S& s, const C&) { s.amplification /= 2; }},
        {"Space, O", {{GLFW_KEY_SPACE}, {GLFW_KEY_O}}, "orbit the camera about the scene centre / pause",
         [](S& s, const C&) { s.orbiting = !s.orbiting; }},
        {"+", {{GLFW_KEY_EQUAL}, {GLFW_KEY_KP_ADD}}, "one more ring light (scenes with a [light_ring])",
         [](S& s, const C& c) { step_lights(s, c, +1); }},
        {"-", {{GLFW_KEY_MINUS}, {GLFW_KEY_KP_SUBTRACT}}, "one ring light fewer",
         [](S& s, const C& c) { step_lights(s, c, -1); }},
        {"]", {{GLFW_KEY_RIGHT_BRACKET}}, "one toon level more (variants with toon_levels)",
         [](S& s, const C& c) { step_param(s, c, stepped_param, +1); }},
        {"[", {{GLFW_KEY_LEFT_BRACKET}}, "one toon level fewer", [](S& s, const C& c) { step_param(s, c, stepped_param, -1); }},
        {"H", {{GLFW_KEY_H}}, "print these keys", [](S&, const C&) { fmt::print("{}", key_listing()); }},
        {"Esc, Q", {{GLFW_KEY_ESCAPE}, {GLFW_KEY_Q}}, "quit", [](S& s, const C&) { s.quit = true; }},
    };
    return table;
}

const KeyBinding* find_binding(int key, int mods) {
    for (const KeyBinding& binding : key_bindings())
        if (std::ranges::any_of(binding.chords, [&](const KeyChord& chord) { return matches(chord, key, mods); }))
            return &binding;
    return nullptr;
}

std::string key_listing() {
    std::string listing;
    for (const KeyBinding& binding : key_bindings()) listing += fmt::format("  {:<17} {}\n", binding.label, binding.help);
    return listing;
}

}  // namespace litbench::view
