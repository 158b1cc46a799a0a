#pragma once
// Per-draw light culling: point and spot lights whose attenuated intensity at
// the mesh's bounding sphere, times what the material can reflect, adds up to
// less than 1/256 (so together they move no pixel by an 8-bit step), and spots
// whose cone misses the sphere, are dropped for that draw. Its ambient term, which the
// lecture's model adds unattenuated, is kept: the dropped lights' La are
// summed into one ambient-only light.
#include <vector>

#include "scene/scene.hpp"

namespace litbench {

struct CulledLights {
    std::vector<EyeLight> lights;  // kept lights, then the ambient-only light if any was dropped
    std::size_t dropped = 0;
};

enum class CullRule {
    budget,  // the dropped lights' summed reach stays under 1/256 (any attenuation)
    range,   // drop lights whose windowed attenuation (attenuation/windowed.glsl) is zero over the mesh
};

CulledLights cull_lights(const std::vector<EyeLight>& lights, const PlacedMesh& mesh, CullRule rule);

}  // namespace litbench
