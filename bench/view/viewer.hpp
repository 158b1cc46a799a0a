#pragma once
// `litbench view`: a window drawing a case live, keys to move through the
// catalogue, and a scripted mode (--frames, --screenshot) for tests.
#include <filesystem>
#include <optional>
#include <string>

#include "draw/render_case.hpp"
#include "view/view_state.hpp"

namespace litbench::view {

struct ViewOptions {
    RenderCase request;  // resolved: scene and variant filled in
    std::string compare;  // W; empty: the next variant
    bool split = false;   // start in the split view
    Difference difference = Difference::off;
    std::optional<int> frames;  // stop after this many
    std::filesystem::path screenshot;  // with frames: the window's last frame as 8-bit PNG
};

// Runs until the window closes, a quit key, or `frames`. InputError when there is no display.
int run_viewer(const Catalogue& catalogue, const DataPaths& paths, const ViewOptions& options);

}  // namespace litbench::view
