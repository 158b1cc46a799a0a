#include "measure/gl_case_probe.hpp"

#include <cmath>
#include <utility>

#include "draw/render_case.hpp"

namespace litbench {

GlCaseProbe::GlCaseProbe(CaseRenderer& renderer, std::string case_id)
    : renderer_(&renderer), case_id_(std::move(case_id)), query_(generate<GlQuery>(glGenQueries)) {}

void GlCaseProbe::set_draws_per_frame(int draws) { renderer_->set_draws_per_frame(draws); }

int GlCaseProbe::draws_per_frame() const { return renderer_->draws_per_frame(); }

TimerTrial GlCaseProbe::trial(int frames, TimerMode mode) {
    if (shaded_share_ >= 1) return run_timer_trial(query_.id(), [&](int f) { renderer_->draw_batch(f); }, frames, mode);
    const double side = std::sqrt(shaded_share_);
    const int width = renderer_->prepared().request.width, height = renderer_->prepared().request.height;
    const auto w = static_cast<GLsizei>(std::lround(width * side)), h = static_cast<GLsizei>(std::lround(height * side));
    glScissor((width - w) / 2, (height - h) / 2, w, h);
    glEnable(GL_SCISSOR_TEST);
    const TimerTrial trial = run_timer_trial(query_.id(), [&](int f) { renderer_->draw_batch(f); }, frames, mode);
    glDisable(GL_SCISSOR_TEST);
    return trial;
}

}  // namespace litbench
