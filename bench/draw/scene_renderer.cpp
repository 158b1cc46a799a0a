#include "draw/scene_renderer.hpp"

#include <cassert>

#include <fmt/core.h>

#include "core/error.hpp"

#include "draw/light_culling.hpp"
#include "draw/uniforms.hpp"

namespace litbench {

namespace {

// World-space lights only make sense to stages that subtract the camera, and
// eye-space lights only to stages that do not: a mismatch would draw a
// plausible but wrong picture.
void require_matching_light_space(const ShaderProgram& program, const VariantSpec& variant) {
    const bool reads_camera = program.uniform("CameraPosition").location >= 0;
    if (reads_camera != variant.world_space)
        throw InputError(fmt::format("{}: [lights] space = \"{}\" but its shaders {} CameraPosition", variant.file.string(),
                                     variant.world_space ? "world" : "eye", reads_camera ? "read" : "never read"));
}

}  // namespace

std::shared_ptr<const SceneMeshes> upload_meshes(const Scene& scene) {
    auto meshes = std::make_shared<SceneMeshes>();
    for (const PlacedMesh& m : scene.meshes) meshes->emplace_back(m.mesh);
    return meshes;
}

SceneRenderer::SceneRenderer(const Scene& scene, const VariantSpec& variant, std::shared_ptr<const ShaderProgram> program,
                             const GlLimits& limits, std::shared_ptr<const SceneMeshes> meshes)
    : scene_(&scene),
      program_(std::move(program)),
      meshes_(meshes ? std::move(meshes) : upload_meshes(scene)),
      lights_(*program_, variant, shader_lights(variant, scene), limits) {
    require_matching_light_space(*program_, variant);
    assert(meshes_->size() == scene.meshes.size());
    for (const PlacedMesh& m : scene.meshes) {
        if (variant.cull_lights == LightCulling::none) {
            lights_per_draw_.push_back(scene.lights.size());
            continue;
        }
        const CulledLights culled = cull_lights(scene.lights, m, variant.cull_lights);
        dropped_lights_ += culled.dropped;
        lights_per_draw_.push_back(culled.lights.size());
        mesh_lights_.emplace_back(*program_, variant, culled.lights, limits);
    }
    set_constants();
}

void SceneRenderer::set_constants() const {
    lights_.apply();
    const FogSpec& fog = scene_->spec.fog;
    set_uniform(*program_, "Fog.MinDist", glm::vec4(fog.min_dist));
    set_uniform(*program_, "Fog.MaxDist", glm::vec4(fog.max_dist));
    set_uniform(*program_, "Fog.Density", glm::vec4(fog.density));
    set_uniform(*program_, "Fog.Color", glm::vec4(fog.color, 1));
    set_uniform(*program_, "ProjectionMatrix", scene_->projection);
    set_uniform(*program_, "CameraPosition", glm::vec4(scene_->camera_world, 1));
    const SceneFeatures& f = scene_->features;
    set_uniform(*program_, "Features.Spot", glm::vec4(f.spot_lights > 0));
    set_uniform(*program_, "Features.Attenuation", glm::vec4(f.attenuation));
    set_uniform(*program_, "Features.Fog", glm::vec4(f.fog));
    set_uniform(*program_, "Features.Specular", glm::vec4(f.specular));
    program_->set_constants_owner(this);
}

void SceneRenderer::draw_frame(const DrawWrapper& around_draw) const {
    const glm::vec3 c = scene_->spec.clear_color;
    glClearColor(c.r, c.g, c.b, 1);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glDepthFunc(draws_per_frame_ > 1 ? GL_LEQUAL : GL_LESS);
    glUseProgram(program_->id());
    if (program_->constants_owner() != this) set_constants();
    lights_.bind();
    for (std::size_t i = 0; i < meshes_->size(); ++i) {
        if (!mesh_lights_.empty()) mesh_lights_[i].bind();
        set_mesh_uniforms(*program_, scene_->meshes[i]);
        const auto draw = [&] { (*meshes_)[i].draw(draws_per_frame_); };
        if (around_draw) around_draw(i, draw);
        else draw();
    }
}

}  // namespace litbench
