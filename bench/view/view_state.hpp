#pragma once
// What the viewer shows, as plain data: which scene and variant, what it is
// compared with, the camera and the case knobs. Keys change a copy of this;
// the viewer rebuilds what changed and keeps the old state if that fails.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/name_table.hpp"
#include "draw/render_case.hpp"

namespace litbench::view {

enum class Difference {
    off,
    against_compared,   // |V - W|
    against_reference,  // |V - float64 reference|
};
inline constexpr NamedValue<Difference> difference_names[] = {
    {Difference::off, "off"}, {Difference::against_compared, "compared"}, {Difference::against_reference, "reference"}};

struct ViewState {
    std::vector<std::string> scenes;  // cycled by the scene keys
    std::size_t scene = 0;
    std::vector<std::string> variants;  // those that apply to the current scene, catalogue order
    std::size_t variant = 0;
    std::string compare;  // --compare; empty (or not applicable here): the variant after V
    int width = 800, height = 600;

    bool split = false;
    Difference difference = Difference::off;
    float amplification = 16;
    bool orbiting = false;
    float orbit = 0;  // radians about the camera's up axis

    std::optional<int> light_count;        // ring lights; empty: the scene's own
    std::map<std::string, double> params;  // overrides, applied to variants that declare them
    bool quit = false;
};

// The state for a resolved case (scene and variant filled in).
ViewState initial_state(const Catalogue& catalogue, const RenderCase& resolved, const std::string& compare);

void step_scene(ViewState& state, const Catalogue& catalogue, int step);
void step_variant(ViewState& state, int step);
void step_lights(ViewState& state, const Catalogue& catalogue, int step);
// Steps `param` of the viewed variant within its bounds; InputError if it has none.
void step_param(ViewState& state, const Catalogue& catalogue, const std::string& param, int step);

const std::string& viewed_variant(const ViewState& state);
// W: --compare where it applies, else the next variant.
const std::string& compared_variant(const ViewState& state);
// Whether W has to be drawn at all.
bool needs_compared(const ViewState& state);

RenderCase case_for(const ViewState& state, const Catalogue& catalogue, const std::string& variant);

}  // namespace litbench::view
