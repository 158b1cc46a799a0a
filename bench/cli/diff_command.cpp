#include <filesystem>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "compare/heatmap.hpp"
#include "compare/image_diff.hpp"
#include "core/error.hpp"
#include "draw/render_case.hpp"

namespace litbench::cli {
namespace {

struct DiffOptions {
    std::string a, b, scene, size = "800x600", heatmap;
    double threshold = 1e-4;
};

// Variant ids have no extension: with one on either side, both are image files.
bool names_image_files(const DiffOptions& o) {
    for (const std::filesystem::path file : {o.a, o.b})
        if (file.has_extension() || std::filesystem::is_regular_file(file)) return true;
    return false;
}

// Two image files, or two variant ids drawn on --scene (default: the first scene they share).
std::pair<Image, Image> load_pair(const CommonOptions& common, const DiffOptions& o) {
    if (names_image_files(o)) {
        for (const std::filesystem::path file : {o.a, o.b})
            if (!std::filesystem::is_regular_file(file)) throw InputError(fmt::format("{}: no such image file", file.string()));
        return {read_image(o.a), read_image(o.b)};
    }
    const Catalogue catalogue = load_catalogue(common);
    const VariantSpec& a = catalogue.variant(o.a);
    const VariantSpec& b = catalogue.variant(o.b);
    std::string scene = o.scene;
    for (const auto& s : a.scenes)
        if (scene.empty() && std::ranges::find(b.scenes, s) != b.scenes.end()) scene = s;
    if (scene.empty()) throw InputError(fmt::format("'{}' and '{}' share no scene; pass --scene", o.a, o.b));
    const auto [w, h] = size_argument(o.size);
    const DataPaths paths = data_paths(common.data_root);
    GlContext context(context_options(common));
    return {render_case(context, catalogue, paths, {.scene = scene, .variant = o.a, .width = w, .height = h}),
            render_case(context, catalogue, paths, {.scene = scene, .variant = o.b, .width = w, .height = h})};
}

}  // namespace

Command add_diff(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("diff", "compare two image files or two variants pixel by pixel");
    auto o = std::make_shared<DiffOptions>();
    sub->add_option("A", o->a, "image file or variant id")->required();
    sub->add_option("B", o->b, "image file or variant id")->required();
    sub->add_option("--scene", o->scene, "scene for two variants");
    sub->add_option("--size", o->size, "WIDTHxHEIGHT for two variants")->capture_default_str();
    sub->add_option("--threshold", o->threshold, "count pixels with a channel over this")->capture_default_str();
    sub->add_option("-o,--output", o->heatmap, "write an abs-difference heatmap here (.png: inferno on the shared log scale, with its colour bar)");
    return {sub, [&common, o] {
                const auto [a, b] = load_pair(common, *o);
                const PixelDiff d = diff_images(a, b, o->threshold);
                fmt::print("max abs error  {:.6g} @ ({}, {}, channel {})\n", d.max_abs, d.max_x, d.max_y, d.max_channel);
                fmt::print("mean abs error {:.6g}\nRMS error      {:.6g}\nPSNR           {:.2f} dB\n", d.mean_abs, d.rms, d.psnr_db);
                fmt::print("pixels over {:.3g}: {} of {} ({:.3f}%)\n", o->threshold, d.pixels_over, d.pixels,
                           100.0 * static_cast<double>(d.pixels_over) / static_cast<double>(d.pixels));
                if (!o->heatmap.empty()) {
                    const Heatmap heatmap = difference_heatmap(a, b);
                    write_heatmap(o->heatmap, heatmap);
                    const std::string worst = heatmap.worst_boxed()
                                                  ? fmt::format("worst {:.3g} at ({}, {}), boxed", heatmap.worst, heatmap.worst_x, heatmap.worst_y)
                                                  : fmt::format("no pixel over {:g}, none boxed", heatmap_floor);
                    fmt::print("heatmap -> {} (log scale shared by every heatmap: black <= {:g}, full colour >= {:g}; {})\n", o->heatmap,
                               heatmap_floor, heatmap_top, worst);
                }
                return 0;
            }};
}

}  // namespace litbench::cli
