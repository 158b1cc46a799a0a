#include "draw/gpu_mesh.hpp"

#include <cstddef>

namespace litbench {

GpuMesh::GpuMesh(const Mesh& mesh)
    : vao_(generate<GlVertexArray>(glGenVertexArrays)),
      vertices_(generate<GlBuffer>(glGenBuffers)),
      indices_(generate<GlBuffer>(glGenBuffers)),
      index_count_(static_cast<GLsizei>(mesh.indices.size())) {
    glBindVertexArray(vao_.id());
    glBindBuffer(GL_ARRAY_BUFFER, vertices_.id());
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.vertices.size() * sizeof(Vertex)), mesh.vertices.data(),
                 GL_STATIC_DRAW);
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, indices_.id());
    glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(mesh.indices.size() * sizeof(std::uint32_t)),
                 mesh.indices.data(), GL_STATIC_DRAW);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, position)));
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, sizeof(Vertex), reinterpret_cast<void*>(offsetof(Vertex, normal)));
    glBindVertexArray(0);
}

void GpuMesh::draw(int instances) const {
    glBindVertexArray(vao_.id());
    if (instances == 1) glDrawElements(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr);
    else glDrawElementsInstanced(GL_TRIANGLES, index_count_, GL_UNSIGNED_INT, nullptr, instances);
}

}  // namespace litbench
