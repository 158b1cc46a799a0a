#pragma once
// Reference images are costly (a G-buffer pass and a double-precision
// evaluation per pixel and light) and shared by every variant with the same
// scene, case and formulas: compute each once.
#include <map>
#include <string>

#include "draw/render_case.hpp"
#include "reference/reference_shading.hpp"

namespace litbench {

class ReferenceCache {
public:
    ReferenceCache(GlContext& context, const DataPaths& paths) : context_(&context), paths_(&paths) {}

    const ReferenceImage& reference(const PreparedCase& prepared);
    const ReferenceModel& model_of(const PreparedCase& prepared);
    const GBuffer& gbuffer(const PreparedCase& prepared);

private:
    GlContext* context_;
    const DataPaths* paths_;
    std::map<std::string, GBuffer> gbuffers_;
    std::map<std::string, ReferenceImage> images_;
    std::map<std::string, ReferenceModel> models_;
};

// What a G-buffer depends on: the scene file, size, tessellation and light count.
std::string geometry_key(const PreparedCase& prepared);

}  // namespace litbench
