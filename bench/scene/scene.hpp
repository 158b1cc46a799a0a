#pragma once
// A scene ready to draw: meshes generated, matrices and lights in eye space,
// with the exact float values the GPU receives (the float64 reference reads
// these same values, so both sides start from bit-identical inputs).
#include <optional>
#include <vector>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "scene/mesh.hpp"
#include "spec/scene_features.hpp"
#include "spec/scene_spec.hpp"

namespace litbench {

struct SceneOptions {
    int width = 800;
    int height = 600;
    std::optional<int> light_count;   // light_ring scenes
    std::optional<int> tessellation;  // torus sides and rings, sphere slices, teapot grid
};

struct EyeLight {
    LightKind kind = LightKind::point;
    glm::vec4 position{0};  // eye space; w = 0 for directional (towards the light)
    // The same light as float world coordinates, for variants that shade in
    // world space (and inherit its rounding far from the origin).
    glm::vec4 world_position{0};
    glm::vec3 world_spot_direction{0, 0, -1};
    glm::vec3 la{0}, ld{0}, ls{0};
    glm::vec3 attenuation{1, 0, 0};
    glm::vec3 spot_direction{0, 0, -1};  // eye space, unit
    float spot_exponent = 0;
    float spot_cutoff_rad = 0;
    float spot_cos_cutoff = 0;  // computed once on the host: the cheaper spot test
    float spot_cos_inner = 1;
    // Where 1 / (Kc + Kl d + Kq d^2) falls to 1/256: the windowed attenuation
    // reaches exactly zero there, so culling beyond it changes nothing.
    float range = 1e30f;
};

// Matrices are composed in double and rounded once: a scene far from the
// origin keeps eye-space (camera-relative) values exact to float precision.
struct PlacedMesh {
    Mesh mesh;
    Material material;
    glm::mat4 model{1};  // world space, origin included
    glm::mat3 world_normal_matrix{1};  // inverse-transpose of mat3(model)
    glm::mat4 model_view{1};
    glm::mat4 mvp{1};
    glm::mat3 normal_matrix{1};  // inverse-transpose of mat3(model_view)
};

struct Scene {
    SceneSpec spec;
    SceneOptions options;
    glm::mat4 view{1};
    glm::mat4 projection{1};
    glm::vec3 camera_world{0};  // the eye as float world coordinates
    std::vector<PlacedMesh> meshes;
    std::vector<EyeLight> lights;
    SceneFeatures features;
};

Scene build_scene(const SceneSpec& spec, const SceneOptions& options);

}  // namespace litbench
