#pragma once
// The viewer's keys as one table: dispatch is a lookup in it and the H
// listing prints it (README.md's Viewer section mirrors it).
#include <string>
#include <vector>

#include "view/view_state.hpp"

namespace litbench::view {

enum class Shift { any, off, on };

struct KeyChord {
    int key;  // GLFW_KEY_*
    Shift shift = Shift::any;
};

struct KeyBinding {
    const char* label;  // how the listing names the keys
    std::vector<KeyChord> chords;
    const char* help;
    void (*apply)(ViewState& state, const Catalogue& catalogue);
};

const std::vector<KeyBinding>& key_bindings();
// The binding for a press, or nullptr.
const KeyBinding* find_binding(int key, int mods);
std::string key_listing();

}  // namespace litbench::view
