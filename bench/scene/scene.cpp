#include "scene/scene.hpp"

#include <cmath>

#include <fmt/core.h>
#include <glm/gtc/matrix_inverse.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "core/error.hpp"

namespace litbench {
namespace {

int param(const ShapeSpec& shape, const char* name) { return static_cast<int>(shape.params.at(name)); }
float fparam(const ShapeSpec& shape, const char* name) { return static_cast<float>(shape.params.at(name)); }

Mesh generate(const ShapeSpec& shape, std::optional<int> tessellation) {
    if (tessellation && *tessellation < 1) throw InputError(fmt::format("tessellation must be at least 1, got {}", *tessellation));
    const int t = tessellation.value_or(0);
    if (shape.kind == "torus")
        return make_torus(fparam(shape, "outer_radius"), fparam(shape, "inner_radius"),
                          t ? std::max(t, 3) : param(shape, "sides"), t ? std::max(t, 3) : param(shape, "rings"));
    if (shape.kind == "sphere")
        return make_sphere(fparam(shape, "radius"), t ? std::max(t, 3) : param(shape, "slices"),
                           t ? std::max(t / 2, 2) : param(shape, "stacks"));
    if (shape.kind == "plane")
        return make_plane(fparam(shape, "xsize"), fparam(shape, "zsize"), param(shape, "xdivs"), param(shape, "zdivs"));
    if (shape.kind == "teapot") return make_teapot(t ? t : param(shape, "grid"));
    return load_obj(shape.obj_file);
}

float attenuation_range(const glm::vec3& k) {
    const double a = k.z, b = k.y, c = k.x - 256.0;  // Kq d^2 + Kl d + Kc = 256
    if (c >= 0) return 0;
    if (a == 0) return b > 0 ? static_cast<float>(-c / b) : 1e30f;
    return static_cast<float>((-b + std::sqrt(b * b - 4 * a * c)) / (2 * a));
}

EyeLight to_eye(const LightSpec& light, const glm::mat4& view) {
    EyeLight eye;
    eye.kind = light.kind;
    const float w = light.kind == LightKind::directional ? 0.0f : 1.0f;
    eye.position = view * glm::vec4(light.position, w);
    eye.la = light.la;
    eye.ld = light.ld;
    eye.ls = light.ls;
    eye.attenuation = light.attenuation;
    eye.range = attenuation_range(light.attenuation);
    if (light.kind == LightKind::spot) {
        eye.spot_direction = glm::normalize(glm::mat3(view) * (light.spot_target - light.position));
        eye.spot_exponent = light.spot_exponent;
        eye.spot_cutoff_rad = glm::radians(light.spot_cutoff_deg);
        eye.spot_cos_cutoff = std::cos(eye.spot_cutoff_rad);
        eye.spot_cos_inner = std::cos(glm::radians(light.spot_inner_deg));
    }
    return eye;
}

}  // namespace

glm::mat4 model_matrix(const Transform& transform) {
    glm::mat4 m = glm::translate(glm::mat4(1), transform.translate);
    m = glm::rotate(m, glm::radians(transform.rotate_deg.z), glm::vec3(0, 0, 1));
    m = glm::rotate(m, glm::radians(transform.rotate_deg.y), glm::vec3(0, 1, 0));
    m = glm::rotate(m, glm::radians(transform.rotate_deg.x), glm::vec3(1, 0, 0));
    return glm::scale(m, transform.scale);
}

Scene build_scene(const SceneSpec& spec, const SceneOptions& options) {
    if (options.width <= 0 || options.height <= 0)
        throw InputError(fmt::format("size must be positive, got {}x{}", options.width, options.height));
    if (options.light_count && *options.light_count < 0)
        throw InputError(fmt::format("light count must not be negative, got {}", *options.light_count));
    Scene scene;
    scene.spec = spec;
    scene.options = options;
    const CameraSpec& c = spec.camera;
    scene.view = glm::lookAt(c.eye, c.center, c.up);
    scene.projection = glm::perspective(glm::radians(c.fovy_deg),
                                        static_cast<float>(options.width) / static_cast<float>(options.height), c.near, c.far);
    for (const MeshSpec& m : spec.meshes) {
        PlacedMesh placed;
        placed.mesh = generate(m.shape, options.tessellation);
        placed.material = m.material;
        placed.model = model_matrix(m.transform);
        placed.model_view = scene.view * placed.model;
        placed.mvp = scene.projection * placed.model_view;
        placed.normal_matrix = glm::inverseTranspose(glm::mat3(placed.model_view));
        scene.meshes.push_back(std::move(placed));
    }
    const std::vector<LightSpec> lights = scene_lights(spec, options.light_count);
    for (const LightSpec& l : lights) scene.lights.push_back(to_eye(l, scene.view));
    scene.features = scene_features(spec, lights);
    return scene;
}

}  // namespace litbench
