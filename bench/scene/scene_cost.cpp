#include "scene/scene_cost.hpp"

#include <algorithm>
#include <filesystem>

#include "scene/teapot_patches.hpp"

namespace litbench {
namespace {

int param(const ShapeSpec& shape, const char* name) { return static_cast<int>(shape.params.at(name)); }

struct MeshCount {
    double vertices = 0, indices = 0;
};

// The generators' own counts (scene/geometry.cpp, scene/teapot.cpp).
MeshCount generated_count(const ShapeSpec& shape, MeshDivisions d) {
    const double a = d.a, b = d.b;
    if (shape.kind == ShapeKind::torus) return {(b + 1) * a, 6 * a * b};
    if (shape.kind == ShapeKind::sphere) return {(a + 1) * (b + 1), 6 * a * (b - 1)};
    if (shape.kind == ShapeKind::plane) return {(a + 1) * (b + 1), 6 * a * b};
    const double patches = static_cast<double>(teapot_data::total_patch_count());
    return {patches * (a + 1) * (a + 1), patches * 6 * a * a};
}

// An OBJ face corner takes at least two bytes ("1 "), and with normals each
// corner becomes its own vertex: an upper bound without reading the file.
MeshCount obj_bound(const std::filesystem::path& file) {
    std::error_code ec;
    const auto size = std::filesystem::file_size(file, ec);
    const double corners = ec ? 0 : static_cast<double>(size) / 2;
    return {corners, 3 * corners};
}

}  // namespace

MeshDivisions mesh_divisions(const ShapeSpec& shape, std::optional<int> tessellation) {
    const int t = tessellation.value_or(0);
    switch (shape.kind) {
    case ShapeKind::torus: return {t ? std::max(t, 3) : param(shape, "sides"), t ? std::max(t, 3) : param(shape, "rings")};
    case ShapeKind::sphere: return {t ? std::max(t, 3) : param(shape, "slices"), t ? std::max(t / 2, 2) : param(shape, "stacks")};
    case ShapeKind::plane: return {param(shape, "xdivs"), param(shape, "zdivs")};
    case ShapeKind::teapot: return {t ? t : param(shape, "grid"), 0};
    case ShapeKind::obj: break;
    }
    return {};
}

// Host copy and GPU buffer of each: interleaved vertices, 32-bit indices.
double SceneCost::mesh_bytes() const { return 2 * (vertices * sizeof(Vertex) + indices * sizeof(std::uint32_t)); }

// The spec, the eye-space copy, and the GPU's copy of each light.
double SceneCost::light_bytes() const { return lights * (sizeof(LightSpec) + 2 * sizeof(EyeLight)); }

// RGBA32F target, 32-bit depth, the float image read back, and the float64
// reference's G-buffer and image: about 100 bytes per pixel.
double SceneCost::image_bytes() const { return pixels * (16 + 4 + 16 + 32 + 32); }

SceneCost estimate_scene_cost(const SceneSpec& spec, const SceneOptions& options) {
    SceneCost cost;
    for (const MeshSpec& m : spec.meshes) {
        const bool obj = m.shape.kind == ShapeKind::obj;
        const MeshCount count = obj ? obj_bound(m.shape.obj_file) : generated_count(m.shape, mesh_divisions(m.shape, options.tessellation));
        cost.obj_bound = cost.obj_bound || obj;
        cost.vertices += count.vertices;
        cost.indices += count.indices;
        cost.largest_mesh_vertices = std::max(cost.largest_mesh_vertices, count.vertices);
        cost.largest_mesh_indices = std::max(cost.largest_mesh_indices, count.indices);
    }
    cost.lights = static_cast<double>(spec.lights.size());
    if (spec.light_ring) cost.lights += options.light_count.value_or(spec.light_ring->count);
    cost.pixels = static_cast<double>(options.width) * static_cast<double>(options.height);
    return cost;
}

}  // namespace litbench
