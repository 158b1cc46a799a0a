#pragma once
// A CaseRenderer as the measurement decisions see it (measure/case_probe.hpp).
#include <string>

#include "gl/objects.hpp"
#include "measure/case_probe.hpp"

namespace litbench {

class CaseRenderer;

class GlCaseProbe final : public CaseProbe {
public:
    GlCaseProbe(CaseRenderer& renderer, std::string case_id);
    const std::string& case_id() const override { return case_id_; }
    void set_draws_per_frame(int draws) override;
    int draws_per_frame() const override;
    void set_shaded_share(double share) override { shaded_share_ = share; }
    TimerTrial trial(int frames, TimerMode mode) override;

private:
    CaseRenderer* renderer_;
    std::string case_id_;
    GlQuery query_;
    double shaded_share_ = 1;
};

}  // namespace litbench
