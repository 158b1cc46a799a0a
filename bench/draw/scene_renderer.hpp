#pragma once
// Draws one scene with one variant's program into a bound render target.
// Everything constant across frames (meshes, lights, fog) is uploaded once.
#include <functional>
#include <memory>
#include <vector>

#include "draw/gpu_mesh.hpp"
#include "draw/light_upload.hpp"
#include "program/program.hpp"
#include "scene/scene.hpp"

namespace litbench {

using SceneMeshes = std::vector<GpuMesh>;  // a scene's meshes, in its order

std::shared_ptr<const SceneMeshes> upload_meshes(const Scene& scene);

class SceneRenderer {
public:
    // `meshes`: the scene's, uploaded by upload_meshes (renderers of one scene
    // may share them); null: its own.
    SceneRenderer(const Scene& scene, const VariantSpec& variant, std::shared_ptr<const ShaderProgram> program,
                  const GlLimits& limits, std::shared_ptr<const SceneMeshes> meshes = nullptr);

    // Clears and draws every mesh; no synchronisation (the caller times it).
    // `around_draw`, where given, is handed each mesh's index and the call
    // that draws it, to wrap (pipeline statistics count per draw).
    using DrawWrapper = std::function<void(std::size_t mesh, const std::function<void()>& draw)>;
    void draw_frame(const DrawWrapper& around_draw = {}) const;
    // The lights each mesh's draw loops over: all the shader's, or where
    // lights are culled, those kept plus the one ambient-only light.
    const std::vector<std::size_t>& lights_per_draw() const { return lights_per_draw_; }
    // Each mesh drawn `draws` times per frame, the copies on the same depth
    // (GL_LEQUAL), so the image is unchanged: how a CPU-bound case is made
    // GPU-bound under a GPU timer.
    void set_draws_per_frame(int draws) { draws_per_frame_ = draws; }
    int draws_per_frame() const { return draws_per_frame_; }
    const ShaderProgram& program() const { return *program_; }
    // Lights culled over all draws of a frame (variants with [lights] cull = true).
    std::size_t dropped_lights() const { return dropped_lights_; }

private:
    void set_constants() const;  // lights, fog, projection: constant across frames
    const Scene* scene_;
    std::shared_ptr<const ShaderProgram> program_;
    std::shared_ptr<const SceneMeshes> meshes_;
    LightUpload lights_;
    std::vector<LightUpload> mesh_lights_;  // per draw, when culling
    std::size_t dropped_lights_ = 0;
    std::vector<std::size_t> lights_per_draw_;
    int draws_per_frame_ = 1;
};

}  // namespace litbench
