#pragma once
// What a scene needs its shader to compute: light kinds and counts, spot
// cones, distance attenuation, fog, and whether any specular term can be
// non-zero. Injected as FEATURE_* defines into every program (a scene-
// specialised shader drops what is 0) and set as the uniform struct Features
// (an uber-shader branches on it, uniformly across the draw).
#include <vector>

#include "spec/shader_inputs.hpp"
#include "spec/scene_spec.hpp"

namespace litbench {

struct SceneFeatures {
    int directional_lights = 0, point_lights = 0, spot_lights = 0;
    bool attenuation = false;  // some light's Kc, Kl, Kq differ from (1, 0, 0)
    bool fog = false;
    bool specular = false;     // some mesh has Ks > 0 and there is a light to reflect

    bool operator==(const SceneFeatures&) const = default;
};

SceneFeatures scene_features(const SceneSpec& scene, const std::vector<LightSpec>& lights);
Defines feature_defines(const SceneFeatures& features);

}  // namespace litbench
