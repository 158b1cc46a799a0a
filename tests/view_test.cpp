#include <cmath>
#include <cstdlib>

#include <gtest/gtest.h>

#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

// The viewer needs a real window, so it runs as the real executable under a
// virtual X server (and, for the error path, with no display at all).
namespace {

bool have_xvfb_run() { return std::system("command -v xvfb-run > /dev/null 2>&1") == 0; }

const std::string under_xvfb = "xvfb-run -a -s '-screen 0 1024x768x24'";

}  // namespace

// The window's pixels go through the same sRGB encoding as write_image's PNG
// path, so a screenshot is `render -o x.png` within one 8-bit step.
TEST(View, ScreenshotMatchesRenderedPng) {
    if (!have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed";
    const auto folder = lt::temporary_folder("view-screenshot");
    const auto shot = folder / "s.png", rendered = folder / "r.png";
    const auto viewed = lt::run_litbench(
        "view --scene perfragment --size 320x240 --frames 30 --screenshot " + shot.string(), under_xvfb);
    ASSERT_EQ(viewed.exit_code, 0) << viewed.output;
    const auto render = lt::run_litbench("render --scene perfragment --size 320x240 -o " + rendered.string());
    ASSERT_EQ(render.exit_code, 0) << render.output;

    const Image a = read_image(shot), b = read_image(rendered);
    ASSERT_EQ(a.width, 320);
    ASSERT_EQ(a.height, 240);
    ASSERT_EQ(b.width, a.width);
    ASSERT_EQ(b.height, a.height);
    ASSERT_EQ(b.channels, a.channels);
    const float one_step = 1.0f / 255.0f;
    std::size_t over = 0, lit = 0;
    float worst = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool differs_from_background = false;
            for (int c = 0; c < a.channels; ++c) {
                const float d = std::abs(a.at(x, y, c) - b.at(x, y, c));
                worst = std::max(worst, d);
                if (d > one_step * 1.001f) ++over;
                if (c < 3 && std::abs(a.at(x, y, c) - a.at(0, 0, c)) > 4 * one_step) differs_from_background = true;
            }
            if (differs_from_background) ++lit;
        }
    EXPECT_EQ(over, 0u) << "worst difference " << worst * 255 << " steps";
    // Not a blank window: the teapot and plane cover a good part of it.
    EXPECT_GT(lit, static_cast<std::size_t>(a.width * a.height / 10));
}

// Split view: the variant left of the seam, --compare right of it, each as `render` draws it.
TEST(View, SplitShowsBothVariantsEitherSideOfTheSeam) {
    if (!have_xvfb_run()) GTEST_SKIP() << "xvfb-run is not installed";
    const auto folder = lt::temporary_folder("view-split");
    const std::string scene = "--scene perfragment --size 320x240 ";
    const auto viewed = lt::run_litbench("view " + scene + "--compare specular/phong --split --frames 3 --screenshot " +
                                             (folder / "s.png").string(),
                                         under_xvfb);
    ASSERT_EQ(viewed.exit_code, 0) << viewed.output;
    for (const char* variant : {"specular/blinn", "specular/phong"}) {
        const auto rendered = lt::run_litbench("render " + scene + "--variant " + variant + " -o " + (folder / "r.png").string());
        ASSERT_EQ(rendered.exit_code, 0) << rendered.output;
        const Image shot = read_image(folder / "s.png"), render = read_image(folder / "r.png");
        const bool left = std::string(variant) == "specular/blinn";
        float worst = 0;
        for (int y = 0; y < shot.height; ++y)
            for (int x = left ? 0 : 161; x < (left ? 160 : shot.width); ++x)
                for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(shot.at(x, y, c) - render.at(x, y, c)));
        EXPECT_LE(worst, 1.001f / 255.0f) << variant << (left ? " (left half)" : " (right half)");
    }
}

TEST(View, WithoutADisplaySaysSoOnOneLine) {
    const auto result = lt::run_litbench("view --scene perfragment", "env -u DISPLAY -u WAYLAND_DISPLAY");
    EXPECT_EQ(result.exit_code, 2) << result.output;
    std::string text = result.output;
    while (!text.empty() && text.back() == '\n') text.pop_back();
    EXPECT_EQ(text.find('\n'), std::string::npos) << result.output;
    EXPECT_NE(text.find("display"), std::string::npos) << result.output;
}
