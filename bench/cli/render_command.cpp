#include <fmt/core.h>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "sweep/sweep.hpp"
#include "draw/render_case.hpp"

namespace litbench::cli {
namespace {

struct RenderOptions {
    std::string scene, variant, size = "800x600", output, all_into;
    std::vector<std::string> sets;
};

RenderCase to_case(const RenderOptions& o) {
    RenderCase c;
    c.scene = o.scene;
    c.variant = o.variant;
    std::tie(c.width, c.height) = size_argument(o.size);
    for (const auto& set : o.sets) {
        const auto [key, value] = assignment_argument(set);
        apply_axis_value(c, key, value, "--set " + key);
    }
    return c;
}

int render_all(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, const RenderOptions& o) {
    for (const SceneSpec& scene : catalogue.scenes()) {
        RenderOptions one = o;
        one.scene = scene.name;
        const Image image = render_case(context, catalogue, paths, to_case(one));
        const auto stem = std::filesystem::path(o.all_into) / scene.name;
        for (const char* ext : {".png", ".exr"}) write_image(stem.string() + ext, image);
        fmt::print("{:<14} {:<28} -> {}.png, .exr\n", scene.name, scene.variant, stem.string());
    }
    return 0;
}

}  // namespace

Command add_render(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("render", "render one frame of a scene with a variant to an image file");
    auto o = std::make_shared<RenderOptions>();
    sub->add_option("--scene", o->scene, "shipped scene name or path to a scene .toml");
    sub->add_option("--variant", o->variant, "variant id (default: the scene's own)");
    sub->add_option("--size", o->size, "WIDTHxHEIGHT")->capture_default_str();
    sub->add_option("--set", o->sets, "override: lights=N, tessellation=N, or a variant parameter (toon_levels=3)");
    auto* out = sub->add_option("-o,--output", o->output, "image file: .exr (float, linear) or .png (8-bit sRGB)");
    auto* all = sub->add_option("--all", o->all_into, "render every shipped scene with its default variant into this folder");
    out->excludes(all);
    return {sub, [&common, o] {
                if (o->output.empty() && o->all_into.empty()) throw InputError("render needs -o FILE (or --all FOLDER)");
                const DataPaths paths = data_paths(common.data_root);
                const Catalogue catalogue = load_catalogue(common);
                if (!o->all_into.empty() && (!o->scene.empty() || !o->variant.empty()))
                    throw InputError("--all renders every scene with its own variant: drop --scene and --variant");
                RenderCase request = to_case(*o);
                if (o->all_into.empty()) request = resolve_case(catalogue, request);  // input errors before any GL work
                GlContext context(context_options(common));
                if (!o->all_into.empty()) return render_all(context, catalogue, paths, *o);
                write_image(o->output, render_case(context, catalogue, paths, request));
                fmt::print("{} ({} on {}, {}) -> {}\n", request.scene, request.variant, context.info().renderer, o->size, o->output);
                return 0;
            }};
}

}  // namespace litbench::cli
