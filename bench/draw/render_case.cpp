#include "draw/render_case.hpp"

#include <cassert>

#include <fmt/core.h>

#include "core/error.hpp"
#include "draw/case_budget.hpp"
#include "program/variant_program.hpp"
#include "spec/scene_features.hpp"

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

PreparedCase prepare_case(const Catalogue& catalogue, const DataPaths& paths, const GlLimits& limits, RenderCase request) {
    request = resolve_case(catalogue, std::move(request));
    const VariantSpec& variant = catalogue.variant(request.variant);
    const SceneSpec scene = catalogue.scene(request.scene);
    return prepare_case(variant, scene, paths, limits, std::move(request));
}

PreparedCase prepare_case(const VariantSpec& variant, const SceneSpec& scene, const DataPaths& paths, const GlLimits& limits,
                          RenderCase request) {
    if (const auto why = why_not_applicable(variant, scene)) throw InputError(*why);
    PreparedCase p;
    p.request = std::move(request);
    p.request.variant = variant.id;
    const RenderCase& c = p.request;
    p.variant = &variant;
    const SceneOptions options{.width = c.width, .height = c.height, .light_count = c.light_count, .tessellation = c.tessellation};
    require_within_budget(scene, options, limits);
    p.scene = build_scene(scene, options);
    const int light_count = static_cast<int>(p.scene.lights.size());
    require_light_capacity(variant, light_count, limits);
    const ProgramCase program_case{.light_count = light_count,
                                   .max_lights = light_capacity(variant, limits),
                                   .params = c.params,
                                   .features = feature_defines(p.scene.features)};
    p.defines = variant_defines(variant, program_case);
    p.sources = variant_sources(variant, paths, program_case);
    return p;
}

CaseBuffers allocate_buffers(const PreparedCase& prepared, ColourFormat format) {
    return {.target = std::make_shared<const RenderTarget>(prepared.request.width, prepared.request.height, 1, format),
            .meshes = upload_meshes(prepared.scene)};
}

CaseRenderer::CaseRenderer(GlContext& context, const PreparedCase& prepared, ProgramCache* programs, CaseBuffers buffers)
    : context_(&context), prepared_(&prepared), buffers_(buffers.target ? std::move(buffers) : allocate_buffers(prepared)) {
    buffers_.target->bind();
    auto program = programs ? programs->get(prepared.sources) : std::make_shared<const ShaderProgram>(prepared.sources);
    renderer_ = std::make_unique<SceneRenderer>(prepared.scene, *prepared.variant, std::move(program), context.info().limits,
                                                buffers_.meshes);
}

void CaseRenderer::set_target(std::shared_ptr<const RenderTarget> target) {
    assert(target->width() == prepared_->request.width && target->height() == prepared_->request.height);
    buffers_.target = std::move(target);
}

void CaseRenderer::draw_batch(int frames) const {
    buffers_.target->bind();
    for (int i = 0; i < frames; ++i) renderer_->draw_frame();
}

void CaseRenderer::draw_wrapped(const SceneRenderer::DrawWrapper& around_draw) const {
    buffers_.target->bind();
    renderer_->draw_frame(around_draw);
}

void CaseRenderer::draw_first() const {
    const RenderTarget& target = *buffers_.target;
    target.bind();
    glScissor(target.width() / 2, target.height() / 2, 1, 1);
    glEnable(GL_SCISSOR_TEST);
    renderer_->draw_frame();
    glDisable(GL_SCISSOR_TEST);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

Image CaseRenderer::read() const {
    Image image = buffers_.target->read();
    context_->throw_pending_errors(
        fmt::format("drawing scene '{}' with variant '{}'", prepared_->request.scene, prepared_->request.variant));
    return image;
}

Image render_case(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, const RenderCase& request) {
    const PreparedCase prepared = prepare_case(catalogue, paths, context.info().limits, request);
    const CaseRenderer renderer(context, prepared);
    renderer.draw_frame();
    return renderer.read();
}

}  // namespace litbench
