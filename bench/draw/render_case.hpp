#pragma once
// The one way through for a single image: scene file + variant file ->
// program -> render target -> float image.
#include <map>
#include <optional>
#include <string>

#include "gl/context.hpp"
#include "image/image.hpp"
#include "spec/catalogue.hpp"

namespace litbench {

struct RenderCase {
    std::string scene;    // shipped name or path; empty: the variant's first scene
    std::string variant;  // id; empty: the scene's default variant
    int width = 800;
    int height = 600;
    std::optional<int> light_count;
    std::optional<int> tessellation;
    std::map<std::string, double> params;
};

// Fills the blanks of `request` from the catalogue and checks the variant
// applies to the scene (InputError naming why not).
RenderCase resolve_case(const Catalogue& catalogue, RenderCase request);

Image render_case(GlContext& context, const Catalogue& catalogue, const DataPaths& paths, const RenderCase& request);

}  // namespace litbench
