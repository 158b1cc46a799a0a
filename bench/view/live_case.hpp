#pragma once
// One variant drawn live into an RGBA32F RenderTarget. The case is prepared
// exactly as `render` prepares it (prepare_case) and drawn by the same
// SceneRenderer; the program is compiled once per case. Orbiting rebuilds the
// scene and the SceneRenderer (lights are uploaded in eye space), not the program.
#include <chrono>
#include <memory>
#include <optional>

#include "draw/render_case.hpp"
#include "measure/timer_mode.hpp"
#include "measure/timer_query_ring.hpp"
#include "view/recent_mean.hpp"

namespace litbench::view {

class LiveCase {
public:
    LiveCase(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, const RenderCase& request);
    LiveCase(const LiveCase&) = delete;
    LiveCase& operator=(const LiveCase&) = delete;

    const RenderCase& request() const { return request_; }  // as asked, before resolve_case filled it
    const PreparedCase& prepared() const { return *prepared_; }

    // The camera eye turned by `radians` about the scene centre, around the camera's up.
    void set_orbit(float radians);
    float orbit() const { return orbit_; }

    // Draws one frame timed the way `mode` says (the validated bracketing of a
    // GL_TIME_ELAPSED query, or glFinish and the wall clock) and leaves the
    // target bound, so the presenter can copy it.
    void draw(TimerMode mode);
    // Frames without timing, for validating the timer.
    void draw_untimed(int frames);
    // Milliseconds per frame over the last second; empty until a result arrives.
    std::optional<double> frame_ms();

private:
    double seconds() const;

    GlContext* context_;
    RenderCase request_;
    std::unique_ptr<PreparedCase> prepared_;  // the SceneRenderer points into it: its address must not change
    CameraSpec home_camera_;
    std::shared_ptr<const ShaderProgram> program_;
    RenderTarget target_;
    std::unique_ptr<SceneRenderer> renderer_;
    TimerQueryRing timer_;
    RecentMean frame_ms_;
    float orbit_ = 0;
    std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

// Same scene, variant, size, light count and parameters.
bool same_case(const RenderCase& a, const RenderCase& b);

}  // namespace litbench::view
