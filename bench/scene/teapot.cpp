// Newell teapot tessellated from its Bezier patches, the way the cookbook's
// Teapot class builds it, with outward normals everywhere and degenerate
// patch corners repaired so every normal is unit length.
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <stdexcept>
#include <vector>

#include <glm/glm.hpp>

#include "scene/mesh.hpp"
#include "scene/teapot_patches.hpp"

namespace litbench {
namespace {

// Evaluated in double: near collapsed patch edges the derivatives are tiny
// differences of nearly equal control points, and float loses them.
using ControlNet = std::array<std::array<glm::dvec3, 4>, 4>;  // [row][column]

// How far inside the patch to look for a tangent plane where an edge has
// collapsed to a point (lid knob top, bottom centre): small enough that the
// normal is indistinguishable from the limit, large enough to be well defined.
constexpr double degenerate_nudge = 1e-3;
// |du x dv| below this is a collapsed edge, not a real tangent plane; true
// tangents are O(1e-3) even next to a collapsed edge at grid 1000.
constexpr double degenerate_cross = 1e-10;

struct Bernstein {
    std::array<double, 4> value;
    std::array<double, 4> slope;
};

Bernstein cubic_bernstein(double t) {
    const double s = 1.0 - t;
    return {{s * s * s, 3.0 * t * s * s, 3.0 * t * t * s, t * t * t},
            {-3.0 * s * s, 3.0 * s * (s - 2.0 * t), 3.0 * t * (2.0 * s - t), 3.0 * t * t}};
}

struct SurfacePoint {
    glm::dvec3 position{0.0};
    glm::dvec3 d_du{0.0};
    glm::dvec3 d_dv{0.0};
};

SurfacePoint evaluate(const ControlNet& net, double u, double v) {
    const Bernstein bu = cubic_bernstein(u);
    const Bernstein bv = cubic_bernstein(v);
    SurfacePoint p;
    for (int row = 0; row < 4; ++row) {
        for (int col = 0; col < 4; ++col) {
            const glm::dvec3& c = net[row][col];
            p.position += bv.value[row] * bu.value[col] * c;
            p.d_du += bv.value[row] * bu.slope[col] * c;
            p.d_dv += bv.slope[row] * bu.value[col] * c;
        }
    }
    return p;
}

glm::dvec3 tangent_cross(const ControlNet& net, double u, double v) {
    const SurfacePoint p = evaluate(net, u, v);
    return glm::cross(p.d_du, p.d_dv);
}

// orientation is +1 where du x dv already points outward, -1 where it does not.
glm::vec3 outward_normal(const ControlNet& net, double u, double v, double orientation) {
    glm::dvec3 n = tangent_cross(net, u, v);
    if (glm::length(n) < degenerate_cross) {
        const double inside_u = glm::clamp(u, degenerate_nudge, 1.0 - degenerate_nudge);
        const double inside_v = glm::clamp(v, degenerate_nudge, 1.0 - degenerate_nudge);
        n = tangent_cross(net, inside_u, inside_v);
    }
    return glm::vec3(orientation * glm::normalize(n));
}

// mirror holds +1 or -1 per axis.
ControlNet control_net(const teapot_data::BasePatch& patch, const glm::dvec3& mirror) {
    ControlNet net{};
    for (int i = 0; i < 16; ++i) {
        const teapot_data::ControlPoint& c = teapot_data::control_points[patch.indices[i]];
        net[i / 4][i % 4] = mirror * glm::dvec3(c.x, c.y, c.z);
    }
    return net;
}

std::vector<glm::dvec3> reflections(const teapot_data::BasePatch& patch) {
    if (patch.mirror_x) return {{1, 1, 1}, {-1, 1, 1}, {1, -1, 1}, {-1, -1, 1}};
    return {{1, 1, 1}, {1, -1, 1}};
}

void append_vertices(Mesh& mesh, const ControlNet& net, int grid, double orientation) {
    for (int j = 0; j <= grid; ++j) {
        const double v = static_cast<double>(j) / grid;
        for (int i = 0; i <= grid; ++i) {
            const double u = static_cast<double>(i) / grid;
            const glm::vec3 position(evaluate(net, u, v).position);
            mesh.vertices.push_back({position, outward_normal(net, u, v, orientation)});
        }
    }
}

// Splitting every quad along the same diagonal keeps one of its two triangles
// non-degenerate even in the quads that touch a collapsed edge.
void append_indices(Mesh& mesh, std::uint32_t first, int grid, bool reverse) {
    const auto stride = static_cast<std::uint32_t>(grid + 1);
    for (int j = 0; j < grid; ++j) {
        for (int i = 0; i < grid; ++i) {
            const std::uint32_t a = first + static_cast<std::uint32_t>(j) * stride + static_cast<std::uint32_t>(i);
            const std::uint32_t b = a + 1;           // +u
            const std::uint32_t c = a + stride + 1;  // +u +v
            const std::uint32_t d = a + stride;      // +v
            // (a, b, c) turns from +u towards +v, i.e. counter-clockwise about du x dv.
            if (reverse) {
                mesh.indices.insert(mesh.indices.end(), {a, c, b, a, d, c});
            } else {
                mesh.indices.insert(mesh.indices.end(), {a, b, c, a, c, d});
            }
        }
    }
}

void append_patch(Mesh& mesh, const ControlNet& net, int grid, double orientation) {
    const auto first = static_cast<std::uint32_t>(mesh.vertices.size());
    append_vertices(mesh, net, grid, orientation);
    append_indices(mesh, first, grid, orientation < 0.0);
}

}  // namespace

Mesh make_teapot(int grid) {
    if (grid < 1) throw std::invalid_argument("make_teapot: grid must be at least 1");

    constexpr std::size_t patches = teapot_data::total_patch_count();
    const auto side = static_cast<std::size_t>(grid) + 1;
    const std::size_t vertex_count = patches * side * side;
    if (vertex_count > std::numeric_limits<std::uint32_t>::max())
        throw std::invalid_argument("make_teapot: grid too large for 32-bit indices");

    Mesh mesh;
    mesh.vertices.reserve(vertex_count);
    mesh.indices.reserve(patches * 6 * static_cast<std::size_t>(grid) * static_cast<std::size_t>(grid));
    for (const teapot_data::BasePatch& patch : teapot_data::base_patches) {
        for (const glm::dvec3& mirror : reflections(patch)) {
            // Every stored patch has du x dv (u along a row, v across rows)
            // pointing out of the teapot, but a single reflection turns a copy
            // inside out: M du x M dv = det(M) M (du x dv).
            const double orientation = mirror.x * mirror.y * mirror.z;
            append_patch(mesh, control_net(patch, mirror), grid, orientation);
        }
    }
    return mesh;
}

}  // namespace litbench
