#pragma once
// A scene as its TOML file describes it, validated, in world space. No GL here.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/vec3.hpp>
#include <toml++/toml.h>
#include <glm/ext/vector_double3.hpp>

#include "core/name_table.hpp"

namespace litbench {

struct CameraSpec {
    glm::vec3 eye{0, 0, 5};
    glm::vec3 center{0, 0, 0};
    glm::vec3 up{0, 1, 0};
    float fovy_deg = 60;
    float near = 0.3f;
    float far = 100;
};

struct Transform {
    glm::vec3 translate{0};
    // Degrees, applied to the mesh about X first, then Y, then Z.
    glm::vec3 rotate_deg{0};
    glm::vec3 scale{1};
};

struct Material {
    glm::vec3 ka{0.1f};
    glm::vec3 kd{0.8f};
    glm::vec3 ks{0};
    float shininess = 1;
};

enum class ShapeKind { torus, sphere, plane, teapot, obj };

struct ShapeSpec {
    ShapeKind kind = ShapeKind::sphere;
    std::map<std::string, double> params;  // the generator's parameters, validated per kind
    std::filesystem::path obj_file;        // kind == obj, resolved against the scene file
};

struct MeshSpec {
    ShapeSpec shape;
    Transform transform;
    Material material;
    // Multiplies every vertex normal after generation: 0 gives zero-length
    // normals and other values non-unit ones (degenerate inputs for `stress`).
    float normal_scale = 1;
};

enum class LightKind { directional, point, spot };
inline constexpr NamedValue<LightKind> light_kind_names[] = {
    {LightKind::directional, "directional"}, {LightKind::point, "point"}, {LightKind::spot, "spot"}};
inline const char* to_string(LightKind kind) { return name_of(light_kind_names, kind); }

struct LightSpec {
    LightKind kind = LightKind::point;
    glm::vec3 position{0};   // point and spot; directional: the direction *towards* the light
    glm::vec3 la{0};         // ambient intensity
    glm::vec3 ld{1};         // diffuse intensity (the lecture's L when ld == ls)
    glm::vec3 ls{1};         // specular intensity
    glm::vec3 attenuation{1, 0, 0};  // Kc, Kl, Kq; (1, 0, 0) means none
    glm::vec3 spot_target{0};        // spot: the point the cone axis passes through
    float spot_exponent = 0;
    float spot_cutoff_deg = 90;
    float spot_inner_deg = 0;        // soft edge: full intensity inside, fading to the cutoff

    bool attenuated() const { return attenuation != glm::vec3(1, 0, 0); }
};

// Lights generated for the light-count axis: placed deterministically.
// How a light ring places its lights: on a circle, or over a sphere.
enum class RingLayout { ring, fibonacci };

struct LightRingSpec {
    RingLayout layout = RingLayout::ring;
    int count = 1;                // default; the `lights` axis overrides it
    glm::vec3 center{0};
    float radius = 1;
    float height = 1;            // ring: y offset above center
    std::vector<glm::vec3> colors{glm::vec3(1)};  // cycled over the lights
    float ambient_scale = 0.25f;                  // La = ambient_scale * L
    glm::vec3 attenuation{1, 0, 0};
};

struct FogSpec {
    bool enabled = false;
    float min_dist = 1, max_dist = 30;
    float density = 0.05f;  // the exponential forms
    glm::vec3 color{0.5f};
};

struct SceneSpec {
    std::string name;  // the file stem
    std::filesystem::path file;
    std::string description;
    std::string variant;  // the variant `render` draws it with when none is given
    // Where the scene sits in world space: camera, meshes and lights are all
    // moved by it, in double precision, before anything is rounded to float.
    glm::dvec3 origin{0};
    CameraSpec camera;
    glm::vec3 clear_color{0};
    std::vector<MeshSpec> meshes;
    std::vector<LightSpec> lights;
    std::optional<LightRingSpec> light_ring;
    FogSpec fog;
};

SceneSpec load_scene(const std::filesystem::path& file);
// A scene from an already parsed table (a stress case's merged overrides);
// `file` names it and resolves relative paths.
SceneSpec load_scene(const toml::table& table, const std::filesystem::path& file);

// The scene's fixed lights followed by its light_ring, with `light_count`
// ring lights when given (the ring's own count otherwise).
std::vector<LightSpec> scene_lights(const SceneSpec& scene, std::optional<int> light_count);

}  // namespace litbench
