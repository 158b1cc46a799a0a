#include "reference/reference_cache.hpp"

#include <fmt/core.h>

namespace litbench {

std::string geometry_key(const PreparedCase& p) {
    const RenderCase& c = p.request;
    return fmt::format("{}|{}x{}|t{}|l{}", p.scene.spec.file.string(), c.width, c.height, c.tessellation.value_or(0),
                       p.scene.lights.size());
}

const ReferenceModel& ReferenceCache::model_of(const PreparedCase& prepared) {
    std::string defines;
    for (const auto& [name, value] : prepared.defines) defines += name + "=" + value + ";";
    const auto [it, inserted] = models_.try_emplace(prepared.variant->id + "|" + defines);
    if (inserted) it->second = reference_model(prepared.sources, prepared.defines);
    return it->second;
}

const GBuffer& ReferenceCache::gbuffer(const PreparedCase& prepared) {
    const std::string geometry = geometry_key(prepared);
    auto g = gbuffers_.find(geometry);
    if (g == gbuffers_.end()) g = gbuffers_.emplace(geometry, render_gbuffer(*context_, prepared.scene, *paths_)).first;
    return g->second;
}

const ReferenceImage& ReferenceCache::reference(const PreparedCase& prepared) {
    const ReferenceModel& model = model_of(prepared);
    const std::string key = geometry_key(prepared) + "|" + model.key();
    if (const auto it = images_.find(key); it != images_.end()) return it->second;
    return images_.emplace(key, reference_image(gbuffer(prepared), prepared.scene, model)).first->second;
}

}  // namespace litbench
