#pragma once
// What a scene will take before any of it is built: a sphere with 1e8 slices
// must be refused in microseconds, not after minutes of allocation. Counts are
// doubles because a hostile file overflows any integer type.
#include "scene/scene.hpp"

namespace litbench {

struct MeshDivisions {
    int a = 0, b = 0;  // torus sides, rings; sphere slices, stacks; plane xdivs, zdivs; teapot grid, -
};

// The divisions a generated mesh is built with: its own, or the tessellation axis.
MeshDivisions mesh_divisions(const ShapeSpec& shape, std::optional<int> tessellation);

struct SceneCost {
    double vertices = 0, indices = 0;  // all meshes
    double largest_mesh_vertices = 0, largest_mesh_indices = 0;
    double lights = 0;
    double pixels = 0;
    bool obj_bound = false;  // OBJ meshes count at most what their file size allows

    double mesh_bytes() const;
    double light_bytes() const;
    double image_bytes() const;
    double bytes() const { return mesh_bytes() + light_bytes() + image_bytes(); }
};

SceneCost estimate_scene_cost(const SceneSpec& spec, const SceneOptions& options);

}  // namespace litbench
