#include "draw/case_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

std::string bytes_text(double bytes) {
    if (bytes < 0x1p20) return fmt::format("{:.1f} KiB", bytes / 0x1p10);
    if (bytes < 0x1p30) return fmt::format("{:.1f} MiB", bytes / 0x1p20);
    return fmt::format("{:.1f} GiB", bytes / 0x1p30);
}

void require_size(const SceneSpec& spec, const SceneOptions& options, const GlLimits& limits) {
    // Zero: not queried (limits made by hand); nothing to hold the size against.
    const int largest = std::min(limits.max_texture_size > 0 ? limits.max_texture_size : INT32_MAX,
                                 limits.max_renderbuffer_size > 0 ? limits.max_renderbuffer_size : INT32_MAX);
    if (options.width > largest || options.height > largest)
        throw InputError(fmt::format("scene '{}' at {}x{}: the device's render targets are at most {}x{} "
                                     "(GL_MAX_TEXTURE_SIZE, GL_MAX_RENDERBUFFER_SIZE)",
                                     spec.name, options.width, options.height, largest, largest));
}

void require_mesh_limits(const SceneSpec& spec, const SceneCost& cost) {
    // 32-bit indices, and glDrawElements takes its index count as a GLsizei.
    constexpr double max_vertices = std::numeric_limits<std::uint32_t>::max();
    constexpr double max_indices = std::numeric_limits<std::int32_t>::max();
    if (cost.largest_mesh_vertices > max_vertices || cost.largest_mesh_indices > max_indices)
        throw InputError(fmt::format("scene '{}': a mesh needs {:.3g} vertices and {:.3g} triangles; one draw takes at most "
                                     "{:.3g} vertices (32-bit indices) and {:.3g} triangles (a GLsizei index count)",
                                     spec.name, cost.largest_mesh_vertices, cost.largest_mesh_indices / 3, max_vertices,
                                     std::floor(max_indices / 3)));
}

void require_memory(const SceneSpec& spec, const SceneOptions& options, const SceneCost& cost, const GlLimits& limits) {
    const double budget = static_cast<double>(limits.memory_budget_bytes);
    if (budget <= 0 || cost.bytes() <= budget) return;
    throw InputError(fmt::format(
        "scene '{}' needs about {} ({}{:.3g} vertices and {:.3g} triangles: {}; {:.3g} lights: {}; {}x{} images: {}), "
        "over the memory budget of {} (--max-memory)",
        spec.name, bytes_text(cost.bytes()), cost.obj_bound ? "up to " : "", cost.vertices, cost.indices / 3, bytes_text(cost.mesh_bytes()),
        cost.lights, bytes_text(cost.light_bytes()), options.width, options.height, bytes_text(cost.image_bytes()), bytes_text(budget)));
}

}  // namespace

void require_within_budget(const SceneSpec& spec, const SceneOptions& options, const GlLimits& limits) {
    const SceneCost cost = estimate_scene_cost(spec, options);
    require_size(spec, options, limits);
    require_mesh_limits(spec, cost);
    require_memory(spec, options, cost, limits);
}

}  // namespace litbench
