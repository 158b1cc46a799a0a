#include "draw/render_case.hpp"

#include <fmt/core.h>

#include "core/error.hpp"
#include "draw/scene_renderer.hpp"
#include "program/variant_program.hpp"
#include "target/render_target.hpp"

namespace litbench {

RenderCase resolve_case(const Catalogue& catalogue, RenderCase request) {
    if (request.scene.empty() && request.variant.empty())
        throw InputError("name a scene (--scene) or a variant (--variant)");
    if (request.scene.empty()) request.scene = catalogue.variant(request.variant).scenes.front();
    const SceneSpec scene = catalogue.scene(request.scene);
    if (request.variant.empty()) {
        if (scene.variant.empty()) throw InputError(fmt::format("{}: scene has no default `variant`; pass --variant", scene.file.string()));
        request.variant = scene.variant;
    }
    if (const auto why = why_not_applicable(catalogue.variant(request.variant), scene)) throw InputError(*why);
    if (request.light_count && !scene.light_ring)
        throw InputError(fmt::format("scene '{}' has fixed lights: a light count needs a [light_ring]", scene.name));
    return request;
}

Image render_case(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, const RenderCase& request) {
    const RenderCase c = resolve_case(catalogue, request);
    const VariantSpec& variant = catalogue.variant(c.variant);
    const Scene scene = build_scene(catalogue.scene(c.scene),
                                    {.width = c.width, .height = c.height, .light_count = c.light_count, .tessellation = c.tessellation});
    require_light_capacity(variant, static_cast<int>(scene.lights.size()), context.info().limits);
    const ProgramCase program_case{.light_count = static_cast<int>(scene.lights.size()),
                                   .max_lights = light_capacity(variant, context.info().limits),
                                   .params = c.params};
    auto program = std::make_shared<const ShaderProgram>(variant_sources(variant, paths, program_case));
    const RenderTarget target(c.width, c.height);
    target.bind();
    const SceneRenderer renderer(scene, variant, program, context.info().limits);
    renderer.draw_frame();
    Image image = target.read();
    context.throw_pending_errors(fmt::format("drawing scene '{}' with variant '{}'", c.scene, c.variant));
    return image;
}

}  // namespace litbench
