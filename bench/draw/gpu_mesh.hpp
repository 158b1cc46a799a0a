#pragma once
// A mesh in GPU memory: interleaved position (location 0) and normal
// (location 1), as the lecture's vertex shaders declare them.
#include "gl/objects.hpp"
#include "scene/mesh.hpp"

namespace litbench {

class GpuMesh {
public:
    explicit GpuMesh(const Mesh& mesh);
    // `instances` > 1 draws the mesh that many times in one call, each copy on
    // the same pixels: GPU work grows, submission does not.
    void draw(int instances = 1) const;

private:
    GlVertexArray vao_;
    GlBuffer vertices_;
    GlBuffer indices_;
    GLsizei index_count_ = 0;
};

}  // namespace litbench
