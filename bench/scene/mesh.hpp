#pragma once
// Triangle meshes as the GPU draws them: interleaved position + normal, 32-bit
// indices. Generators follow the cookbook's parameterisations so triangle
// counts match docs/shading.md, Scenes.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <glm/vec3.hpp>

namespace litbench {

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
};

struct Mesh {
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;  // three per triangle, counter-clockwise

    std::size_t triangle_count() const { return indices.size() / 3; }
};

// 2 * sides * rings triangles; ring in the XY plane around the Z axis.
Mesh make_torus(float outer_radius, float inner_radius, int sides, int rings);
// 2 * slices * (stacks - 1) triangles; poles on the Y axis.
Mesh make_sphere(float radius, int slices, int stacks);
// 2 * xdivs * zdivs triangles in the XZ plane, normal +Y, centred on the origin.
Mesh make_plane(float xsize, float zsize, int xdivs, int zdivs);
// Newell teapot from its 32 Bezier patches: 64 * grid^2 triangles, Z up.
Mesh make_teapot(int grid);
// Wavefront OBJ; area-weighted vertex normals when the file has none.
Mesh load_obj(const std::filesystem::path& file);
// The same from the file's text; `name` stands for the file in messages.
Mesh parse_obj(const std::string& text, const std::string& name);

}  // namespace litbench
