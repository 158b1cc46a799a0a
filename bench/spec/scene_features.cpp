#include "spec/scene_features.hpp"

#include <algorithm>

namespace litbench {

SceneFeatures scene_features(const SceneSpec& scene, const std::vector<LightSpec>& lights) {
    SceneFeatures f;
    for (const LightSpec& l : lights) {
        f.directional_lights += l.kind == LightKind::directional;
        f.point_lights += l.kind == LightKind::point;
        f.spot_lights += l.kind == LightKind::spot;
        f.attenuation |= l.kind != LightKind::directional && l.attenuated();
    }
    f.fog = scene.fog.enabled;
    f.specular = !lights.empty() && std::ranges::any_of(scene.meshes, [](const MeshSpec& m) {
        return m.material.ks.x > 0 || m.material.ks.y > 0 || m.material.ks.z > 0;
    });
    return f;
}

Defines feature_defines(const SceneFeatures& f) {
    return {{"FEATURE_DIRECTIONAL", std::to_string(f.directional_lights > 0)},
            {"FEATURE_POINT", std::to_string(f.point_lights > 0)},
            {"FEATURE_SPOT", std::to_string(f.spot_lights > 0)},
            {"FEATURE_ATTENUATION", std::to_string(f.attenuation)},
            {"FEATURE_FOG", std::to_string(f.fog)},
            {"FEATURE_SPECULAR", std::to_string(f.specular)}};
}

}  // namespace litbench
