#pragma once
// Per-draw light culling: point and spot lights whose attenuated intensity at
// the mesh's bounding sphere, times what the material can reflect, adds up to
// less than 1/256 (so together they move no pixel by an 8-bit step), and spots
// whose cone misses the sphere, are dropped for that draw. Its ambient term, which the
// lecture's model adds unattenuated, is kept: the dropped lights' La are
// summed into one ambient-only light.
#include <vector>

#include "scene/scene.hpp"
#include "spec/variant_spec.hpp"

namespace litbench {

struct CulledLights {
    std::vector<EyeLight> lights;  // kept lights, then the ambient-only light if any was dropped
    std::size_t dropped = 0;
};

// `rule`: budget or range (not none).
CulledLights cull_lights(const std::vector<EyeLight>& lights, const PlacedMesh& mesh, LightCulling rule);

}  // namespace litbench
