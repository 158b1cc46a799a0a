#include "draw/light_culling.hpp"

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

namespace litbench {
namespace {

constexpr float faintest = 1.0f / 256.0f;

struct Sphere {
    glm::vec3 centre;
    float radius;
};

Sphere eye_space_bounds(const PlacedMesh& mesh) {
    glm::vec3 lo(INFINITY), hi(-INFINITY);
    std::vector<glm::vec3> points;
    points.reserve(mesh.mesh.vertices.size());
    for (const Vertex& v : mesh.mesh.vertices) {
        points.push_back(glm::vec3(mesh.model_view * glm::vec4(v.position, 1)));
        lo = glm::min(lo, points.back());
        hi = glm::max(hi, points.back());
    }
    const glm::vec3 centre = (lo + hi) * 0.5f;
    float radius = 0;
    for (const glm::vec3& p : points) radius = std::max(radius, glm::distance(p, centre));
    return {centre, radius * 1.001f};  // a hair more, for rounding in the transform
}

float brightest(const glm::vec3& v) { return std::max({v.x, v.y, v.z}); }

// The most this light can add to any channel of any pixel of the mesh, or
// infinity when it cannot be bounded (directional, or the mesh around the light).
float largest_contribution(const EyeLight& light, const Sphere& sphere, float reflectance) {
    if (light.position.w == 0) return INFINITY;
    const glm::vec3 to_centre = sphere.centre - glm::vec3(light.position);
    const float distance = glm::length(to_centre);
    if (distance <= sphere.radius) return INFINITY;
    if (light.kind == LightKind::spot) {
        // The cone misses the sphere when the angle to its centre, less the angle it subtends, exceeds the cutoff.
        const float to_axis = std::acos(std::clamp(glm::dot(to_centre / distance, light.spot_direction), -1.0f, 1.0f));
        if (to_axis - std::asin(sphere.radius / distance) > light.spot_cutoff_rad) return 0;
    }
    const float nearest = distance - sphere.radius;
    const glm::vec3 k = light.attenuation;
    return std::max(brightest(light.ld), brightest(light.ls)) * reflectance / (k.x + k.y * nearest + k.z * nearest * nearest);
}

// Beyond its range a windowed light adds exactly nothing.
bool out_of_range(const EyeLight& light, const Sphere& sphere) {
    return light.position.w != 0 && glm::distance(sphere.centre, glm::vec3(light.position)) - sphere.radius >= light.range;
}

}  // namespace

CulledLights cull_lights(const std::vector<EyeLight>& lights, const PlacedMesh& mesh, LightCulling rule) {
    const Sphere sphere = eye_space_bounds(mesh);
    const float reflectance = brightest(mesh.material.kd) + brightest(mesh.material.ks);
    CulledLights out;
    EyeLight ambient_only;
    ambient_only.position = glm::vec4(0, 0, 1, 0);
    ambient_only.ld = ambient_only.ls = glm::vec3(0);
    ambient_only.la = glm::vec3(0);
    // Dropped lights add up: spend one 8-bit step on the faintest first.
    std::vector<std::pair<float, std::size_t>> by_contribution;
    for (std::size_t i = 0; i < lights.size(); ++i) by_contribution.emplace_back(largest_contribution(lights[i], sphere, reflectance), i);
    std::ranges::stable_sort(by_contribution);
    std::vector<bool> dropped(lights.size(), false);
    float spent = 0;
    for (const auto& [contribution, i] : by_contribution) {
        if (rule == LightCulling::range) {
            dropped[i] = out_of_range(lights[i], sphere);
            continue;
        }
        if (spent + contribution >= faintest) break;
        spent += contribution;
        dropped[i] = true;
    }
    for (std::size_t i = 0; i < lights.size(); ++i) {
        if (!dropped[i]) {
            out.lights.push_back(lights[i]);
        } else {
            ambient_only.la += lights[i].la;
            ++out.dropped;
        }
    }
    if (out.dropped > 0) out.lights.push_back(ambient_only);
    return out;
}

}  // namespace litbench
