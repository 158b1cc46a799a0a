#include <algorithm>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "draw/render_case.hpp"
#include "scene/scene.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

constexpr int width = 320, height = 240;

struct Rect {
    int x0 = width, y0 = height, x1 = -1, y1 = -1;
    bool contains(int x, int y, int margin) const {
        return x >= x0 - margin && x <= x1 + margin && y >= y0 - margin && y <= y1 + margin;
    }
};

// Screen-space bounds of a mesh's vertices in front of the camera (row 0 at the top).
Rect projected_bounds(const PlacedMesh& mesh) {
    Rect r;
    for (const Vertex& v : mesh.mesh.vertices) {
        const glm::vec4 clip = mesh.mvp * glm::vec4(v.position, 1);
        if (clip.w <= 0) {  // behind the eye: the mesh can reach any pixel
            return Rect{0, 0, width - 1, height - 1};
        }
        const glm::vec2 ndc = glm::vec2(clip) / clip.w;
        const int x = static_cast<int>((ndc.x * 0.5f + 0.5f) * width);
        const int y = static_cast<int>((0.5f - ndc.y * 0.5f) * height);
        r.x0 = std::min(r.x0, x), r.y0 = std::min(r.y0, y), r.x1 = std::max(r.x1, x), r.y1 = std::max(r.y1, y);
    }
    return r;
}

bool is_background(const Image& image, int x, int y, glm::vec3 clear) {
    for (int c = 0; c < 3; ++c)
        if (image.at(x, y, c) != clear[c]) return false;
    return true;
}

class SceneRender : public ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(SceneRender, IsFiniteNotConstantAndLitWhereTheGeometryIs) {
    const SceneSpec spec = lt::catalogue().scene(GetParam());
    const Image image = render_case(lt::context(), lt::catalogue(), lt::data(),
                                    {.scene = spec.name, .variant = {}, .width = width, .height = height});
    ASSERT_TRUE(lt::all_finite(image));
    const auto [lo, hi] = std::ranges::minmax_element(image.pixels);
    ASSERT_GT(*hi - *lo, 0.05f) << "image is nearly constant";

    const Scene scene = build_scene(spec, {.width = width, .height = height});
    std::vector<Rect> bounds;
    for (const auto& m : scene.meshes) bounds.push_back(projected_bounds(m));
    int lit_outside = 0, lit_in_first = 0, first_area = 0;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const bool lit = !is_background(image, x, y, spec.clear_color);
            const bool inside = std::ranges::any_of(bounds, [&](const Rect& r) { return r.contains(x, y, 2); });
            lit_outside += lit && !inside;
            if (bounds[0].contains(x, y, 0)) {
                ++first_area;
                lit_in_first += lit;
            }
        }
    EXPECT_EQ(lit_outside, 0) << "pixels drawn where no mesh projects";
    ASSERT_GT(first_area, 0) << "the scene's first mesh is off screen";
    EXPECT_GT(lit_in_first, first_area / 4) << "the first mesh's screen area is mostly background";
}

INSTANTIATE_TEST_SUITE_P(Shipped, SceneRender,
                         ::testing::ValuesIn([] {
                             std::vector<std::string> names;
                             for (const auto& s : lt::catalogue().scenes()) names.push_back(s.name);
                             return names;
                         }()),
                         [](const auto& info) { return info.param; });
