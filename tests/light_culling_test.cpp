#include <cmath>

#include <gtest/gtest.h>

#include "draw/render_case.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

struct Drawn {
    Image image;
    std::size_t dropped;
};

Drawn draw(const std::string& variant, const std::string& scene, int lights) {
    const PreparedCase p = prepare_case(lt::catalogue(), lt::data(), lt::context().info().limits,
                                        {.scene = scene, .variant = variant, .width = 320, .height = 240, .light_count = lights});
    const CaseRenderer renderer(lt::context(), p);
    renderer.draw_frame();
    return {renderer.read(), renderer.dropped_lights()};
}

int largest_8bit_step(const Image& a, const Image& b) {
    int worst = 0;
    for (std::size_t i = 0; i < a.pixels.size(); ++i) {
        const auto q = [](float v) { return static_cast<int>(std::lround(std::clamp(v, 0.0f, 1.0f) * 255)); };
        worst = std::max(worst, std::abs(q(a.pixels[i]) - q(b.pixels[i])));
    }
    return worst;
}

}  // namespace

TEST(LightCulling, NeverMovesAPixelByMoreThanOne8BitStep) {
    for (int lights : {1, 16, 64})
        for (const auto& [culling, full] : {std::pair{"multilight/ssbo-culled", "multilight/ssbo-attenuated"},
                                            std::pair{"multilight/ssbo-windowed-culled", "multilight/ssbo-windowed"}}) {
            const Drawn culled = draw(culling, "lightfield", lights);
            const Drawn all = draw(full, "lightfield", lights);
            EXPECT_EQ(all.dropped, 0u);
            EXPECT_LE(largest_8bit_step(culled.image, all.image), 1) << culling << " with " << lights << " lights";
        }
}

TEST(LightCulling, RangeCullingDropsMostLightsAndChangesNothing) {
    const std::size_t draws = lt::catalogue().scene("lightfield").meshes.size();
    for (int lights : {16, 64}) {
        const Drawn culled = draw("multilight/ssbo-windowed-culled", "lightfield", lights);
        const Drawn all = draw("multilight/ssbo-windowed", "lightfield", lights);
        EXPECT_GT(culled.dropped, draws * lights / 2) << "of " << draws * lights << " light-draw pairs";
        EXPECT_EQ(largest_8bit_step(culled.image, all.image), 0) << lights << " lights";
    }
    // The budget rule drops only what its 1/256 budget allows.
    EXPECT_GT(draw("multilight/ssbo-culled", "lightfield", 64).dropped, 0u);
}
