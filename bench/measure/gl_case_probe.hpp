#pragma once
// A CaseRenderer as the measurement decisions see it (measure/case_probe.hpp).
#include "gl/objects.hpp"
#include "measure/case_probe.hpp"

namespace litbench {

class CaseRenderer;

class GlCaseProbe final : public CaseProbe {
public:
    explicit GlCaseProbe(CaseRenderer& renderer);
    void set_draws_per_frame(int draws) override;
    int draws_per_frame() const override;
    void set_shaded_share(double share) override { shaded_share_ = share; }
    TimerTrial trial(int frames, TimerMode mode) override;

private:
    CaseRenderer* renderer_;
    GlQuery query_;
    double shaded_share_ = 1;
};

}  // namespace litbench
