#include <fstream>
#include <iterator>

#include <fmt/core.h>
#include <glm/geometric.hpp>
#include <tiny_obj_loader.h>

#include "core/error.hpp"
#include "scene/mesh.hpp"
#include "scene/obj_check.hpp"

namespace litbench {
namespace {

glm::vec3 at(const std::vector<tinyobj::real_t>& values, int index) {
    const auto i = static_cast<std::size_t>(index) * 3;
    return {values[i], values[i + 1], values[i + 2]};
}

// Area weighting falls out of the unnormalised face cross product, whose
// length is twice the triangle's area.
void add_area_weighted_normals(Mesh& mesh) {
    for (auto& v : mesh.vertices) v.normal = glm::vec3(0);
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        Vertex& a = mesh.vertices[mesh.indices[t]];
        Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
        a.normal += face;
        b.normal += face;
        c.normal += face;
    }
    for (auto& v : mesh.vertices) {
        const float length = glm::length(v.normal);
        v.normal = length > 0 ? v.normal / length : glm::vec3(0, 1, 0);  // unreferenced or degenerate-only vertex
    }
}

// The line check above should make this unreachable; it stays so that a
// line the two parsers read differently can never index past the arrays.
void require_indices_in_range(const tinyobj::ObjReader& reader, const std::string& name) {
    const auto& attrib = reader.GetAttrib();
    const auto vertices = static_cast<int>(attrib.vertices.size() / 3), normals = static_cast<int>(attrib.normals.size() / 3);
    for (const auto& shape : reader.GetShapes())
        for (const auto& index : shape.mesh.indices)
            if (index.vertex_index < 0 || index.vertex_index >= vertices || index.normal_index < -1 || index.normal_index >= normals)
                throw InputError(fmt::format("{}: a face refers past the {} vertices and {} normals", name, vertices, normals));
}

}  // namespace

Mesh load_obj(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(fmt::format("{}: cannot read OBJ file", file.string()));
    return parse_obj({std::istreambuf_iterator<char>(in), {}}, file.string());
}

Mesh parse_obj(const std::string& text, const std::string& name) {
    const std::string geometry = check_obj_text(text, name);
    tinyobj::ObjReader reader;
    tinyobj::ObjReaderConfig config;
    config.triangulate = true;
    if (!reader.ParseFromString(geometry, "", config))
        throw InputError(fmt::format("{}: cannot load OBJ: {}", name, reader.Error()));
    // Every warning means something was skipped or guessed.
    if (!reader.Warning().empty()) throw InputError(fmt::format("{}: OBJ file refused: {}", name, reader.Warning()));
    const auto& attrib = reader.GetAttrib();
    const bool has_normals = !attrib.normals.empty();
    require_indices_in_range(reader, name);

    Mesh mesh;
    if (!has_normals) {
        // Shared positions, so that normals average over the faces around each vertex.
        for (std::size_t i = 0; i < attrib.vertices.size() / 3; ++i)
            mesh.vertices.push_back({at(attrib.vertices, static_cast<int>(i)), glm::vec3(0)});
    }
    for (const auto& shape : reader.GetShapes())
        for (const auto& index : shape.mesh.indices) {
            if (has_normals && index.normal_index >= 0) {
                mesh.indices.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
                mesh.vertices.push_back({at(attrib.vertices, index.vertex_index),
                                         glm::normalize(at(attrib.normals, index.normal_index))});
            } else if (has_normals) {
                throw InputError(fmt::format("{}: some faces have normals and some do not", name));
            } else {
                mesh.indices.push_back(static_cast<std::uint32_t>(index.vertex_index));
            }
        }
    if (mesh.indices.empty()) throw InputError(fmt::format("{}: OBJ file has no faces", name));
    if (!has_normals) add_area_weighted_normals(mesh);
    return mesh;
}

}  // namespace litbench
