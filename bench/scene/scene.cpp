#include "scene/scene.hpp"

#include <cmath>

#include <fmt/core.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"
#include "scene/scene_cost.hpp"

namespace litbench {
namespace {

float fparam(const ShapeSpec& shape, const char* name) { return static_cast<float>(shape.params.at(name)); }

Mesh generate(const ShapeSpec& shape, std::optional<int> tessellation) {
    if (tessellation && *tessellation < 1) throw InputError(fmt::format("tessellation must be at least 1, got {}", *tessellation));
    const MeshDivisions d = mesh_divisions(shape, tessellation);
    switch (shape.kind) {
    case ShapeKind::torus: return make_torus(fparam(shape, "outer_radius"), fparam(shape, "inner_radius"), d.a, d.b);
    case ShapeKind::sphere: return make_sphere(fparam(shape, "radius"), d.a, d.b);
    case ShapeKind::plane: return make_plane(fparam(shape, "xsize"), fparam(shape, "zsize"), d.a, d.b);
    case ShapeKind::teapot: return make_teapot(d.a);
    case ShapeKind::obj: break;
    }
    return load_obj(shape.obj_file);
}

float attenuation_range(const glm::vec3& k) {
    const double a = k.z, b = k.y, c = k.x - 256.0;  // Kq d^2 + Kl d + Kc = 256
    if (c >= 0) return 0;
    if (a == 0) return b > 0 ? static_cast<float>(-c / b) : 1e30f;
    return static_cast<float>((-b + std::sqrt(b * b - 4 * a * c)) / (2 * a));
}

glm::dvec3 d3(const glm::vec3& v) { return glm::dvec3(v); }

EyeLight to_eye(const LightSpec& light, const glm::dmat4& view, const glm::dvec3& origin) {
    EyeLight eye;
    eye.kind = light.kind;
    const bool directional = light.kind == LightKind::directional;
    const double w = directional ? 0.0 : 1.0;
    const glm::dvec3 world = directional ? d3(light.position) : origin + d3(light.position);
    eye.position = glm::vec4(view * glm::dvec4(world, w));
    eye.world_position = glm::vec4(glm::vec3(world), static_cast<float>(w));
    eye.la = light.la;
    eye.ld = light.ld;
    eye.ls = light.ls;
    eye.attenuation = light.attenuation;
    eye.range = attenuation_range(light.attenuation);
    if (light.kind == LightKind::spot) {
        const glm::dvec3 axis = d3(light.spot_target) - d3(light.position);
        eye.spot_direction = glm::vec3(glm::normalize(glm::dmat3(view) * axis));
        eye.world_spot_direction = glm::vec3(glm::normalize(axis));
        eye.spot_exponent = light.spot_exponent;
        eye.spot_cutoff_rad = glm::radians(light.spot_cutoff_deg);
        eye.spot_cos_cutoff = std::cos(eye.spot_cutoff_rad);
        eye.spot_cos_inner = std::cos(glm::radians(light.spot_inner_deg));
    }
    return eye;
}

glm::dmat4 model_matrix(const Transform& transform, const glm::dvec3& origin) {
    glm::dmat4 m = glm::translate(glm::dmat4(1), origin + d3(transform.translate));
    m = glm::rotate(m, glm::radians(double(transform.rotate_deg.z)), glm::dvec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(double(transform.rotate_deg.y)), glm::dvec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(double(transform.rotate_deg.x)), glm::dvec3(1, 0, 0));
    return glm::scale(m, d3(transform.scale));
}

void scale_normals(Mesh& mesh, float scale) {
    if (scale == 1) return;
    for (Vertex& v : mesh.vertices) v.normal *= scale;
}

}  // namespace

Scene build_scene(const SceneSpec& spec, const SceneOptions& options) {
    if (options.width <= 0 || options.height <= 0)
        throw InputError(fmt::format("size must be positive, got {}x{}", options.width, options.height));
    if (options.light_count && *options.light_count < 0)
        throw InputError(fmt::format("light count must not be negative, got {}", *options.light_count));
    Scene scene;
    scene.spec = spec;
    scene.options = options;
    const CameraSpec& c = spec.camera;
    const glm::dmat4 view = glm::lookAt(spec.origin + d3(c.eye), spec.origin + d3(c.center), d3(c.up));
    const glm::dmat4 projection = glm::perspective(glm::radians(double(c.fovy_deg)),
                                                   double(options.width) / double(options.height), double(c.near), double(c.far));
    scene.view = glm::mat4(view);
    scene.projection = glm::mat4(projection);
    scene.camera_world = glm::vec3(spec.origin + d3(c.eye));
    for (const MeshSpec& m : spec.meshes) {
        PlacedMesh placed;
        placed.mesh = generate(m.shape, options.tessellation);
        scale_normals(placed.mesh, m.normal_scale);
        placed.material = m.material;
        const glm::dmat4 model = model_matrix(m.transform, spec.origin);
        const glm::dmat4 model_view = view * model;
        placed.model = glm::mat4(model);
        placed.world_normal_matrix = glm::mat3(glm::inverseTranspose(glm::dmat3(model)));
        placed.model_view = glm::mat4(model_view);
        placed.mvp = glm::mat4(projection * model_view);
        placed.normal_matrix = glm::mat3(glm::inverseTranspose(glm::dmat3(model_view)));
        scene.meshes.push_back(std::move(placed));
    }
    const std::vector<LightSpec> lights = scene_lights(spec, options.light_count);
    for (const LightSpec& l : lights) scene.lights.push_back(to_eye(l, view, spec.origin));
    scene.features = scene_features(spec, lights);
    return scene;
}

}  // namespace litbench
