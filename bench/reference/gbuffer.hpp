#pragma once
// The G-buffer pass: what the rasteriser hands each per-fragment shader
// (interpolated eye-space position and normal, and the mesh it came from),
// read back as float for the float64 reference.
#include <vector>

#include "gl/context.hpp"
#include "scene/scene.hpp"
#include "spec/catalogue.hpp"

namespace litbench {

struct GBuffer {
    int width = 0, height = 0;
    std::vector<float> position;  // xyz eye space, w: mesh index or -1 for background; row 0 at the top
    std::vector<float> normal;    // xyz interpolated (not unit), w: 1 front face, -1 back face

    bool covered(std::size_t pixel) const { return position[pixel * 4 + 3] >= 0; }
    std::size_t covered_pixels() const;
};

GBuffer render_gbuffer(GlContext& context, const Scene& scene, const DataPaths& paths);

}  // namespace litbench
