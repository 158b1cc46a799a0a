#include "view/viewer.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>

#include <fmt/core.h>

#include "core/error.hpp"
#include "reference/reference_cache.hpp"
#include "view/keys.hpp"
#include "view/live_case.hpp"
#include "view/presenter.hpp"
#include "view/view_state.hpp"
#include "view/window.hpp"

namespace litbench::view {
namespace {

constexpr float orbit_radians_per_second = 0.5f;
constexpr double title_period_s = 0.25;

std::string milliseconds(std::optional<double> ms) { return ms ? fmt::format("{:.3f} ms", *ms) : "… ms"; }

Layout layout_of(const ViewState& state) {
    if (state.difference != Difference::off) return Layout::difference;
    return state.split ? Layout::split : Layout::single;
}

class Viewer {
public:
    Viewer(const Catalogue& catalogue, const DataPaths& paths, const ViewOptions& options)
        : catalogue_(catalogue),
          paths_(paths),
          options_(options),
          window_(options.request.width, options.request.height, "litbench view"),
          context_(GlContext::adopt_current(window_.context_api())),
          presenter_(paths, options.request.width, options.request.height),
          state_(initial_state(catalogue, options.request, options.compare)) {
        state_.split = options.split;
        state_.difference = options.difference;
        // Input errors in the starting case end the viewer; later ones only undo a key.
        rebuild();
        // Scripted runs go as fast as they can; interactive ones follow the display.
        window_.swap_interval(options.frames ? 0 : 1);
    }

    int run() {
        fmt::print("litbench view: {} with {} on {} ({}); H lists the keys\n", scene(), viewed_variant(state_),
                   context_.info().renderer, window_.context_api());
        std::fflush(stdout);
        auto last = std::chrono::steady_clock::now();
        for (int frame = 1; !window_.should_close() && !state_.quit; ++frame) {
            for (const KeyPress& press : window_.poll_keys())
                if (const KeyBinding* binding = find_binding(press.key, press.mods)) apply(*binding);
            const auto now = std::chrono::steady_clock::now();
            advance_orbit(std::chrono::duration<float>(now - last).count());
            last = now;
            draw();
            if (options_.frames && frame >= *options_.frames) {
                if (!options_.screenshot.empty()) save_screenshot();
                window_.swap_buffers();
                break;
            }
            window_.swap_buffers();
            update_title();
        }
        if (options_.frames && !options_.screenshot.empty() && !screenshot_saved_)
            throw DeviceError(fmt::format("the window closed before frame {}: no screenshot", *options_.frames));
        return 0;
    }

private:
    const std::string& scene() const { return state_.scenes[state_.scene]; }

    // A key changes a copy of the state; when the cases cannot follow (a
    // variant over the device's light limit, a reference that cannot be
    // computed) the message is printed and the old state kept.
    void apply(const KeyBinding& binding) {
        ViewState next = state_;
        try {
            binding.apply(next, catalogue_);
            change_to(std::move(next));
        } catch (const InputError& e) {
            fmt::print(stderr, "litbench view: {}\n", e.what());
        }
    }

    void change_to(ViewState next) {
        const ViewState before = state_;
        state_ = std::move(next);
        try {
            rebuild();
        } catch (const InputError&) {
            state_ = before;
            rebuild();
            throw;
        }
    }

    void advance_orbit(float seconds) {
        if (!state_.orbiting) return;
        ViewState next = state_;
        next.orbit = std::fmod(next.orbit + seconds * orbit_radians_per_second, 2 * std::numbers::pi_v<float>);
        try {
            change_to(std::move(next));
        } catch (const InputError& e) {
            fmt::print(stderr, "litbench view: {}\n", e.what());
            state_.orbiting = false;
        }
    }

    // Brings the live cases, camera and reference in line with state_.
    void rebuild() {
        const RenderCase viewed = case_for(state_, catalogue_, viewed_variant(state_));
        if (!viewed_ || !same_case(viewed_->request(), viewed)) {
            viewed_ = std::make_unique<LiveCase>(context_, catalogue_, paths_, viewed);
            reference_ = nullptr;
        }
        if (needs_compared(state_)) {
            const RenderCase compared = case_for(state_, catalogue_, compared_variant(state_));
            if (!compared_ || !same_case(compared_->request(), compared))
                compared_ = std::make_unique<LiveCase>(context_, catalogue_, paths_, compared);
        }
        if (viewed_->orbit() != state_.orbit) {
            references_.reset();  // cached by geometry and formulas, not by camera
            reference_ = nullptr;
        }
        viewed_->set_orbit(state_.orbit);
        if (needs_compared(state_)) compared_->set_orbit(state_.orbit);
        if (state_.difference == Difference::against_reference && reference_ == nullptr) {
            if (!references_) references_ = std::make_unique<ReferenceCache>(context_, paths_);
            reference_ = &references_->reference(viewed_->prepared());
            reference_loaded_ = false;
        }
    }

    // The timer is validated against the wall clock once, as `run` does; when
    // no bracketing agrees the title shows wall time per frame instead.
    TimerMode timer_mode() {
        if (!timer_) {
            timer_ = decide_timer_mode(run_timer_trials([this](int frames) { viewed_->draw_untimed(frames); }, 1, 3));
            fmt::print(stderr, "litbench view: timer {} ({})\n", to_string(timer_->mode), timer_->reason);
        }
        return timer_->mode;
    }

    void draw() {
        viewed_->draw(timer_mode());
        presenter_.capture(Slot::primary);
        if (needs_compared(state_)) {
            compared_->draw(timer_mode());
            presenter_.capture(Slot::secondary);
            reference_loaded_ = false;
        } else if (state_.difference == Difference::against_reference && !reference_loaded_) {
            presenter_.load_reference(*reference_);
            reference_loaded_ = true;
        }
        const auto [width, height] = window_.framebuffer_size();
        presenter_.present(layout_of(state_), state_.amplification, width, height);
        context_.throw_pending_errors(fmt::format("viewing scene '{}' with variant '{}'", scene(), viewed_variant(state_)));
    }

    void save_screenshot() {
        const auto [width, height] = window_.framebuffer_size();
        write_encoded_image(options_.screenshot, presenter_.read_back_buffer(width, height));
        context_.throw_pending_errors("reading the window");
        screenshot_saved_ = true;
        fmt::print("{} ({}, {}x{} window) -> {}\n", scene(), viewed_variant(state_), width, height,
                   options_.screenshot.string());
    }

    void update_title() {
        const auto now = std::chrono::steady_clock::now();
        if (now - last_title_ < std::chrono::duration<double>(title_period_s)) return;
        last_title_ = now;
        // GPU times are means over the last second.
        const char* clock = timer_mode() == TimerMode::wall ? "wall" : "GPU";
        std::string title = fmt::format("{} · {} · {} {}", viewed_variant(state_), scene(), clock, milliseconds(viewed_->frame_ms()));
        if (needs_compared(state_)) title += fmt::format(" | {} {}", compared_variant(state_), milliseconds(compared_->frame_ms()));
        if (state_.difference == Difference::against_compared) title += fmt::format(" · |V-W| x{}", state_.amplification);
        if (state_.difference == Difference::against_reference) title += fmt::format(" · |V-reference| x{}", state_.amplification);
        if (state_.difference == Difference::off && state_.split) title += " · split";
        if (state_.light_count) title += fmt::format(" · {} ring lights", *state_.light_count);
        for (const auto& [name, value] : viewed_->request().params) title += fmt::format(" · {}={}", name, value);
        if (state_.orbiting) title += " · orbit";
        window_.set_title(title);
    }

    const Catalogue& catalogue_;
    const DataPaths& paths_;
    ViewOptions options_;
    // Declaration order is teardown order in reverse: GL objects go while the
    // window's context is still current, GLFW last.
    GlfwSession glfw_;
    Window window_;
    GlContext context_;
    Presenter presenter_;
    ViewState state_;
    std::optional<TimerDecision> timer_;
    std::unique_ptr<LiveCase> viewed_;
    std::unique_ptr<LiveCase> compared_;
    std::unique_ptr<ReferenceCache> references_;
    const ReferenceImage* reference_ = nullptr;  // owned by references_
    bool reference_loaded_ = false;              // whether the secondary slot holds it
    std::chrono::steady_clock::time_point last_title_{};
    bool screenshot_saved_ = false;
};

}  // namespace

int run_viewer(const Catalogue& catalogue, const DataPaths& paths, const ViewOptions& options) {
    Viewer viewer(catalogue, paths, options);
    return viewer.run();
}

}  // namespace litbench::view
