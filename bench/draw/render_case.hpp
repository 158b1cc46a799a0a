#pragma once
// The one way through: scene file + variant file -> program -> render target
// -> float image. prepare_case does everything that needs no GL (and so
// reports input errors before any GL work); CaseRenderer owns the GL side and
// can draw the same case many times (the harness does).
#include <map>
#include <memory>
#include <optional>
#include <string>

#include "draw/scene_renderer.hpp"
#include "gl/context.hpp"
#include "image/image.hpp"
#include "program/program_cache.hpp"
#include "spec/catalogue.hpp"
#include "target/render_target.hpp"

namespace litbench {

struct RenderCase {
    std::string scene;    // shipped name or path; empty: the variant's first scene
    std::string variant;  // id; empty: the scene's default variant
    int width = 800;
    int height = 600;
    std::optional<int> light_count;
    std::optional<int> tessellation;
    std::map<std::string, double> params;
};

struct PreparedCase {
    RenderCase request;  // blanks filled
    const VariantSpec* variant = nullptr;
    Scene scene;
    Defines defines;
    ProgramSources sources;
};

// Fills the blanks of `request` from the catalogue and checks the variant
// applies to the scene (InputError naming why not).
RenderCase resolve_case(const Catalogue& catalogue, RenderCase request);

PreparedCase prepare_case(const Catalogue& catalogue, const DataPaths& paths, const GlLimits& limits, RenderCase request);
// The same for a scene that is not in the catalogue (a stress case's);
// `request.scene` only names it.
PreparedCase prepare_case(const VariantSpec& variant, const SceneSpec& scene, const DataPaths& paths, const GlLimits& limits,
                          RenderCase request);

// What a case draws into and from. The members of a group share one set per
// visit, so that where the target and the meshes lie in memory is common to
// every member and cancels in their ratios (docs/driver-behaviour.md).
struct CaseBuffers {
    std::shared_ptr<const RenderTarget> target;
    std::shared_ptr<const SceneMeshes> meshes;
};

CaseBuffers allocate_buffers(const PreparedCase& prepared, ColourFormat format = ColourFormat::rgba32f);

class CaseRenderer {
public:
    // With a cache, a program whose sources were compiled before is reused.
    // Without `buffers`, the renderer allocates its own.
    CaseRenderer(GlContext& context, const PreparedCase& prepared, ProgramCache* programs = nullptr, CaseBuffers buffers = {});
    void draw_frame() const { renderer_->draw_frame(); }
    // Binds this case's target and draws `frames` frames back to back.
    void draw_batch(int frames) const;
    // One frame into this case's target, each draw wrapped (SceneRenderer::draw_frame).
    void draw_wrapped(const SceneRenderer::DrawWrapper& around_draw) const;
    const std::vector<std::size_t>& lights_per_draw() const { return renderer_->lights_per_draw(); }
    // A first frame that pays the first-use costs (the driver compiles on the
    // first draw; the target's memory is touched) but shades only the pixel
    // at the centre: costs of a frame that no one measures, at a fraction.
    void draw_first() const;
    void set_draws_per_frame(int draws) { renderer_->set_draws_per_frame(draws); }
    int draws_per_frame() const { return renderer_->draws_per_frame(); }
    const PreparedCase& prepared() const { return *prepared_; }
    // Draws into `target` from now on (of the case's size): a run on a GPU
    // times into RGBA8 and scores a frame drawn into RGBA32F.
    void set_target(std::shared_ptr<const RenderTarget> target);
    std::size_t dropped_lights() const { return renderer_->dropped_lights(); }
    // The target's colour: this renderer's last frame unless another one
    // sharing the target drew since. Also turns pending GL errors into a DeviceError.
    Image read() const;

private:
    GlContext* context_;
    const PreparedCase* prepared_;
    CaseBuffers buffers_;
    std::unique_ptr<SceneRenderer> renderer_;
};

Image render_case(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, const RenderCase& request);

}  // namespace litbench
