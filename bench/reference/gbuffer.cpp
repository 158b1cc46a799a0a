#include "reference/gbuffer.hpp"

#include "draw/gpu_mesh.hpp"
#include "draw/uniforms.hpp"
#include "program/program.hpp"
#include "target/render_target.hpp"

namespace litbench {
namespace {

// The per-fragment variants' vertex stage: the reference sees exactly their
// interpolated inputs. Its normals are normalised safely, so a zero-length
// normal reaches the reference as zero rather than NaN.
constexpr const char* reference_vertex_stage = "perfragment.vert";
constexpr const char* reference_unit_normal = "unit_normal/safe.glsl";
constexpr const char* gbuffer_fragment_stage = "gbuffer.frag";

}  // namespace

std::size_t GBuffer::covered_pixels() const {
    std::size_t n = 0;
    for (std::size_t p = 0; p < position.size() / 4; ++p) n += covered(p) ? 1 : 0;
    return n;
}

GBuffer render_gbuffer(GlContext& context, const Scene& scene, const DataPaths& paths) {
    const ShaderProgram program({assemble_source(paths.shaders(), reference_vertex_stage, {{"unit_normal", reference_unit_normal}}, {}),
                                 assemble_source(paths.shaders(), gbuffer_fragment_stage, {}, {})});
    const RenderTarget target(scene.options.width, scene.options.height, 2);
    target.bind();
    glClearColor(0, 0, 0, -1);  // w = -1: no mesh
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glUseProgram(program.id());
    for (std::size_t i = 0; i < scene.meshes.size(); ++i) {
        const GpuMesh mesh(scene.meshes[i].mesh);
        set_mesh_uniforms(program, scene.meshes[i]);
        set_uniform(program, "MeshIndex", glm::vec4(static_cast<float>(i)));
        mesh.draw();
    }
    GBuffer g{target.width(), target.height(), target.read(0).pixels, target.read(1).pixels};
    context.throw_pending_errors("the G-buffer pass");
    return g;
}

}  // namespace litbench
