#include <cmath>
#include <numbers>

#include <glm/geometric.hpp>

#include "scene/mesh.hpp"

namespace litbench {
namespace {

constexpr float two_pi = 2 * std::numbers::pi_v<float>;

std::uint32_t u32(int value) { return static_cast<std::uint32_t>(value); }

void add_quad(Mesh& mesh, int a, int b, int c, int d) {
    // a-b-c-d counter-clockwise seen from the side the normals face.
    for (int i : {a, b, c, a, c, d}) mesh.indices.push_back(u32(i));
}

}  // namespace

Mesh make_torus(float outer_radius, float inner_radius, int sides, int rings) {
    Mesh mesh;
    for (int ring = 0; ring <= rings; ++ring) {
        const float u = two_pi * static_cast<float>(ring) / static_cast<float>(rings);
        for (int side = 0; side < sides; ++side) {
            const float v = two_pi * static_cast<float>(side) / static_cast<float>(sides);
            const float r = outer_radius + inner_radius * std::cos(v);
            mesh.vertices.push_back({{r * std::cos(u), r * std::sin(u), inner_radius * std::sin(v)},
                                     glm::normalize(glm::vec3(std::cos(v) * std::cos(u), std::cos(v) * std::sin(u), std::sin(v)))});
        }
    }
    for (int ring = 0; ring < rings; ++ring)
        for (int side = 0; side < sides; ++side) {
            const int next_side = (side + 1) % sides;
            add_quad(mesh, ring * sides + side, (ring + 1) * sides + side, (ring + 1) * sides + next_side,
                     ring * sides + next_side);
        }
    return mesh;
}

Mesh make_sphere(float radius, int slices, int stacks) {
    Mesh mesh;
    for (int i = 0; i <= slices; ++i) {
        const float theta = two_pi * static_cast<float>(i) / static_cast<float>(slices);
        for (int j = 0; j <= stacks; ++j) {
            const float phi = std::numbers::pi_v<float> * static_cast<float>(j) / static_cast<float>(stacks);
            const glm::vec3 n(std::sin(phi) * std::cos(theta), std::cos(phi), std::sin(phi) * std::sin(theta));
            mesh.vertices.push_back({radius * n, n});
        }
    }
    // The first and last stack are fans around a pole: one triangle per slice each.
    for (int i = 0; i < slices; ++i) {
        const int here = i * (stacks + 1), next = (i + 1) * (stacks + 1);
        for (int j = 0; j < stacks; ++j) {
            if (j != 0) for (int k : {here + j, next + j, next + j + 1}) mesh.indices.push_back(u32(k));
            if (j != stacks - 1) for (int k : {here + j, next + j + 1, here + j + 1}) mesh.indices.push_back(u32(k));
        }
    }
    return mesh;
}

Mesh make_plane(float xsize, float zsize, int xdivs, int zdivs) {
    Mesh mesh;
    for (int iz = 0; iz <= zdivs; ++iz)
        for (int ix = 0; ix <= xdivs; ++ix) {
            const float x = xsize * (static_cast<float>(ix) / static_cast<float>(xdivs) - 0.5f);
            const float z = zsize * (static_cast<float>(iz) / static_cast<float>(zdivs) - 0.5f);
            mesh.vertices.push_back({{x, 0, z}, {0, 1, 0}});
        }
    const int row = xdivs + 1;
    for (int iz = 0; iz < zdivs; ++iz)
        for (int ix = 0; ix < xdivs; ++ix) {
            const int a = iz * row + ix;
            add_quad(mesh, a, a + row, a + row + 1, a + 1);
        }
    return mesh;
}

}  // namespace litbench
