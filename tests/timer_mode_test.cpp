// decide_timer_mode (measure/timer_mode.hpp): which bracketing of a batch is
// trusted, from trials of each against the wall clock.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "measure/timer_mode.hpp"

using namespace litbench;

namespace {

// Three trials of each bracketing, each reading `plain`, `flush` and
// `per_frame` of the wall clock's 10 ms.
std::vector<TimerTrial> trials(double plain, double flush, double per_frame) {
    std::vector<TimerTrial> t;
    for (int i = 0; i < 3; ++i) {
        t.push_back({TimerMode::plain, plain * 10e6, 10e6});
        t.push_back({TimerMode::flush, flush * 10e6, 10e6});
        t.push_back({TimerMode::flush_each_frame, per_frame * 10e6, 10e6});
    }
    return t;
}

}  // namespace

TEST(TimerMode, PlainTimerThatAgreesIsChosen) {
    const TimerDecision d = decide_timer_mode(trials(0.97, 0.98, 0.98));
    EXPECT_EQ(d.mode, TimerMode::plain);
    EXPECT_NEAR(d.agreement, 0.97, 1e-9);
}

TEST(TimerMode, DeferredRasterisationNeedsTheFlush) {
    // llvmpipe as docs/driver-behaviour.md measured it: 1/250 without the flush.
    const TimerDecision d = decide_timer_mode(trials(1.0 / 250, 0.99, 0.99));
    EXPECT_EQ(d.mode, TimerMode::flush);
}

TEST(TimerMode, NoAgreeingModeFallsBackToTheWallClockAndSaysWhy) {
    const TimerDecision d = decide_timer_mode(trials(0.004, 0.03, 0.7));
    EXPECT_EQ(d.mode, TimerMode::wall);
    EXPECT_NE(d.reason.find("no timer bracketing agrees"), std::string::npos) << d.reason;
    EXPECT_NE(d.reason.find("0.700"), std::string::npos) << d.reason;
    EXPECT_EQ(decide_timer_mode(trials(1.3, 1.4, 1.5)).mode, TimerMode::wall) << "over-reporting is no agreement either";
}
