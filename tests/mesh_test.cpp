#include <cmath>
#include <fstream>

#include <glm/geometric.hpp>
#include <gtest/gtest.h>

#include "core/error.hpp"
#include "scene/mesh.hpp"
#include "test_support.hpp"

using namespace litbench;

namespace {

void expect_unit_normals(const Mesh& mesh) {
    for (const Vertex& v : mesh.vertices) {
        ASSERT_TRUE(std::isfinite(v.normal.x) && std::isfinite(v.normal.y) && std::isfinite(v.normal.z));
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-5f);
    }
}

// Counter-clockwise seen from outside: the face normal agrees with the vertex normals.
double fraction_consistent_winding(const Mesh& mesh) {
    int agree = 0, counted = 0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
        if (glm::length(face) < 1e-9f) continue;
        ++counted;
        agree += glm::dot(face, a.normal + b.normal + c.normal) > 0;
    }
    return counted ? static_cast<double>(agree) / counted : 0;
}

}  // namespace

TEST(Mesh, TorusHasTwoTrianglesPerSideAndRing) {
    const Mesh torus = make_torus(0.7f, 0.3f, 50, 50);
    EXPECT_EQ(torus.triangle_count(), 2u * 50 * 50);
    expect_unit_normals(torus);
    EXPECT_EQ(fraction_consistent_winding(torus), 1.0);
    EXPECT_EQ(make_torus(1.3125f, 0.5625f, 12, 16).triangle_count(), 2u * 12 * 16);
}

TEST(Mesh, TeapotHas64GridSquaredTriangles) {
    for (int grid : {1, 4, 14}) EXPECT_EQ(make_teapot(grid).triangle_count(), 64u * grid * grid) << grid;
    const Mesh teapot = make_teapot(14);
    EXPECT_EQ(teapot.triangle_count(), 12544u);
    expect_unit_normals(teapot);
    EXPECT_EQ(fraction_consistent_winding(teapot), 1.0);
}

TEST(Mesh, PlaneAndSphereCounts) {
    const Mesh plane = make_plane(10, 10, 100, 100);
    EXPECT_EQ(plane.triangle_count(), 2u * 100 * 100);
    expect_unit_normals(plane);
    EXPECT_EQ(fraction_consistent_winding(plane), 1.0);
    const Mesh sphere = make_sphere(1, 40, 20);
    EXPECT_EQ(sphere.triangle_count(), 2u * 40 * 19);
    expect_unit_normals(sphere);
    EXPECT_EQ(fraction_consistent_winding(sphere), 1.0);
    for (const Vertex& v : sphere.vertices) ASSERT_NEAR(glm::dot(v.normal, v.position), 1.0f, 1e-5f);
}

TEST(Mesh, ObjWithoutNormalsGetsAreaWeightedNormals) {
    const auto folder = litbench::testing::temporary_folder("obj");
    // Two triangles meet at the origin: area 8 facing +z and area 2 facing +y.
    std::ofstream(folder / "corner.obj") << "v 0 0 0\nv 4 0 0\nv 0 4 0\nv 0 0 1\nf 1 2 3\nf 1 4 2\n";
    const Mesh mesh = load_obj(folder / "corner.obj");
    EXPECT_EQ(mesh.triangle_count(), 2u);
    expect_unit_normals(mesh);
    const glm::vec3 expected = glm::normalize(8.0f * glm::vec3(0, 0, 1) + 2.0f * glm::vec3(0, 1, 0));
    EXPECT_NEAR(glm::distance(mesh.vertices[0].normal, expected), 0, 1e-6);
}

TEST(Mesh, BrokenObjIsAnInputError) {
    const auto folder = litbench::testing::temporary_folder("badobj");
    std::ofstream(folder / "empty.obj") << "# nothing here\n";
    EXPECT_THROW(load_obj(folder / "empty.obj"), InputError);
    EXPECT_THROW(load_obj(folder / "missing.obj"), InputError);
}
