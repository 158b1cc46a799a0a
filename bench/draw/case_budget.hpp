#pragma once
// Refuses a case the device or the memory budget cannot hold, before a byte of
// it is allocated, saying what it needs against the limit.
#include "gl/context.hpp"
#include "scene/scene_cost.hpp"

namespace litbench {

// InputError naming the scene, its need and the limit it exceeds.
void require_within_budget(const SceneSpec& spec, const SceneOptions& options, const GlLimits& limits);

}  // namespace litbench
