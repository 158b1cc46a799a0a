#include "view/live_case.hpp"

#include <tuple>

#include <fmt/core.h>
#include <glm/gtc/matrix_transform.hpp>

namespace litbench::view {
namespace {

CameraSpec orbited(const CameraSpec& home, float radians) {
    CameraSpec camera = home;
    const glm::mat4 turn = glm::rotate(glm::mat4(1), radians, glm::normalize(home.up));
    camera.eye = home.center + glm::vec3(turn * glm::vec4(home.eye - home.center, 0));
    return camera;
}

}  // namespace

bool same_case(const RenderCase& a, const RenderCase& b) {
    return std::tie(a.scene, a.variant, a.width, a.height, a.light_count, a.tessellation, a.params) ==
           std::tie(b.scene, b.variant, b.width, b.height, b.light_count, b.tessellation, b.params);
}

LiveCase::LiveCase(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, const RenderCase& request)
    : context_(&context),
      request_(request),
      prepared_(std::make_unique<PreparedCase>(prepare_case(catalogue, paths, context.info().limits, request))),
      home_camera_(prepared_->scene.spec.camera),
      program_(std::make_shared<const ShaderProgram>(prepared_->sources)),
      target_(prepared_->request.width, prepared_->request.height),
      renderer_(std::make_unique<SceneRenderer>(prepared_->scene, *prepared_->variant, program_, context.info().limits)) {
    context.throw_pending_errors(fmt::format("preparing variant '{}'", prepared_->request.variant));
}

void LiveCase::set_orbit(float radians) {
    if (radians == orbit_) return;
    SceneSpec spec = prepared_->scene.spec;
    spec.camera = orbited(home_camera_, radians);
    const SceneOptions options = prepared_->scene.options;
    // The old renderer only points at the scene; it draws nothing before it is replaced.
    prepared_->scene = build_scene(spec, options);
    renderer_ = std::make_unique<SceneRenderer>(prepared_->scene, *prepared_->variant, program_, context_->info().limits);
    orbit_ = radians;
}

double LiveCase::seconds() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void LiveCase::draw_untimed(int frames) {
    target_.bind();
    for (int i = 0; i < frames; ++i) renderer_->draw_frame();
}

void LiveCase::draw(TimerMode mode) {
    if (mode == TimerMode::wall) {
        const double start = seconds();
        draw_untimed(1);
        glFinish();
        frame_ms_.add(seconds(), (seconds() - start) * 1e3);
        return;
    }
    timer_.begin();
    draw_timed_batch([this](int frames) { draw_untimed(frames); }, 1, mode);
    timer_.end();
    const double now = seconds();
    for (const std::uint64_t ns : timer_.poll()) frame_ms_.add(now, static_cast<double>(ns) * 1e-6);
}

std::optional<double> LiveCase::frame_ms() { return frame_ms_.mean(seconds()); }

}  // namespace litbench::view
