#include <fmt/core.h>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "view/viewer.hpp"

namespace litbench::cli {
namespace {

struct ViewCommandOptions {
    std::string scene, variant, compare, size = "800x600", screenshot;
    std::optional<int> frames;
    bool split = false;
    std::string difference = "off";
};

std::vector<std::string> difference_view_names() {
    std::vector<std::string> names;
    for (const auto& e : view::difference_names) names.emplace_back(e.name);
    return names;
}

}  // namespace

Command add_view(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("view", "open a window drawing a scene live (needs a display; H lists the keys)");
    auto o = std::make_shared<ViewCommandOptions>();
    sub->add_option("--scene", o->scene, "shipped scene name or path to a scene .toml");
    sub->add_option("--variant", o->variant, "variant id (default: the scene's own)");
    sub->add_option("--compare", o->compare, "variant for the split and difference views (default: the next one)");
    sub->add_option("--size", o->size, "WIDTHxHEIGHT of the render target and the window")->capture_default_str();
    sub->add_flag("--split", o->split, "start in the split view: the variant left, --compare right");
    sub->add_option("--difference", o->difference, "start in a difference view: |V - W| (compared) or |V - float64 reference|")
        ->check(CLI::IsMember(difference_view_names()))
        ->capture_default_str();
    auto* frames = sub->add_option("--frames", o->frames, "draw this many frames, then exit")->check(CLI::PositiveNumber);
    sub->add_option("--screenshot", o->screenshot, "with --frames: save the window's last frame (8-bit sRGB .png)")
        ->needs(frames);
    return {sub, [&common, o] {
                if (!common.device.empty())
                    throw InputError("--device picks an EGL device; view draws with the display's OpenGL");
                const DataPaths paths = data_paths(common.data_root);
                const Catalogue catalogue = load_catalogue(common);
                view::ViewOptions options;
                options.request.scene = o->scene;
                options.request.variant = o->variant;
                std::tie(options.request.width, options.request.height) = size_argument(o->size);
                // Input errors before a window opens, as `render` reports them before any GL work.
                options.request = resolve_case(catalogue, options.request);
                if (!o->compare.empty())
                    if (const auto why = why_not_applicable(catalogue.variant(o->compare), catalogue.scene(options.request.scene)))
                        throw InputError("--compare: " + *why);
                if (!o->screenshot.empty() && std::filesystem::path(o->screenshot).extension() != ".png")
                    throw InputError(fmt::format("--screenshot {}: the window's 8-bit pixels are saved as .png", o->screenshot));
                options.compare = o->compare;
                options.frames = o->frames;
                options.screenshot = o->screenshot;
                options.split = o->split;
                options.difference = value_named(view::difference_names, o->difference).value_or(view::Difference::off);
                return view::run_viewer(catalogue, paths, options);
            }};
}

}  // namespace litbench::cli
