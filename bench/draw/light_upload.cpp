#include "draw/light_upload.hpp"

#include <algorithm>
#include <limits>

#include <fmt/core.h>

#include "core/error.hpp"
#include "draw/uniforms.hpp"

namespace litbench {
namespace {

constexpr int packed_vec4s = 7;
constexpr int packed_bytes = packed_vec4s * 16;
// Default-block room kept for matrices, material, fog and counts.
constexpr int reserved_vec4s = 32;

struct LightMember {
    const char* name;  // the lecture's member names
    glm::vec4 (*value)(const EyeLight&);
};

const LightMember light_members[] = {
    {"Position", [](const EyeLight& l) { return l.position; }},
    {"La", [](const EyeLight& l) { return glm::vec4(l.la, 0); }},
    {"L", [](const EyeLight& l) { return glm::vec4(l.ld, 0); }},
    {"Ld", [](const EyeLight& l) { return glm::vec4(l.ld, 0); }},
    {"Ls", [](const EyeLight& l) { return glm::vec4(l.ls, 0); }},
    {"Attenuation", [](const EyeLight& l) { return glm::vec4(l.attenuation, 0); }},
    {"Direction", [](const EyeLight& l) { return glm::vec4(l.spot_direction, 0); }},
    {"Exponent", [](const EyeLight& l) { return glm::vec4(l.spot_exponent); }},
    {"Cutoff", [](const EyeLight& l) { return glm::vec4(l.spot_cutoff_rad); }},
    {"CosCutoff", [](const EyeLight& l) { return glm::vec4(l.spot_cos_cutoff); }},
    {"CosInner", [](const EyeLight& l) { return glm::vec4(l.spot_cos_inner); }},
};

void set_struct(const ShaderProgram& program, const std::string& prefix, const EyeLight& light) {
    for (const LightMember& m : light_members) set_uniform(program, prefix + "." + m.name, m.value(light));
}

}  // namespace

int light_array_vec4s(const GlLimits& limits) {
    // Per-vertex variants evaluate lights in the vertex stage: the smaller limit binds.
    const int components = std::min(limits.max_uniform_components_fragment, limits.max_uniform_components_vertex);
    return std::max(0, components / 4 - reserved_vec4s);
}

int light_capacity(const VariantSpec& variant, const GlLimits& limits) {
    switch (variant.storage) {
        case LightStorage::uniform: return 1;
        case LightStorage::uniform_array: return light_array_vec4s(limits) / variant.vec4s_per_light;
        case LightStorage::ubo: return limits.max_uniform_block_size / packed_bytes;
        case LightStorage::ssbo:
            return static_cast<int>(std::min<long long>(limits.max_shader_storage_block_size / packed_bytes,
                                                        std::numeric_limits<int>::max()));
    }
    return 0;
}

void require_light_capacity(const VariantSpec& variant, int count, const GlLimits& limits) {
    const int capacity = light_capacity(variant, limits);
    if (count > capacity)
        throw InputError(fmt::format("variant '{}' ({} storage) holds at most {} lights on this device; asked for {}",
                                     variant.id, to_string(variant.storage), capacity, count));
}

std::vector<EyeLight> shader_lights(const VariantSpec& variant, const Scene& scene) {
    if (!variant.world_space) return scene.lights;
    std::vector<EyeLight> lights = scene.lights;
    for (EyeLight& l : lights) {
        // Two nearby floats subtract exactly (Sterbenz), so this keeps exactly
        // the rounding of float world coordinates: the world formulation's error.
        const glm::vec3 world(l.world_position);
        l.position = glm::vec4(world - scene.camera_world * l.world_position.w, l.world_position.w);
        l.spot_direction = l.world_spot_direction;
    }
    return lights;
}

std::vector<float> pack_lights(const std::vector<EyeLight>& lights) {
    std::vector<float> packed;
    packed.reserve(lights.size() * packed_vec4s * 4);
    for (const EyeLight& l : lights) {
        const glm::vec4 rows[packed_vec4s] = {
            l.position,
            glm::vec4(l.la, 0),
            glm::vec4(l.ld, 0),
            glm::vec4(l.ls, 0),
            glm::vec4(l.attenuation, static_cast<float>(l.kind)),  // w: 0 directional, 1 point, 2 spot
            glm::vec4(l.spot_direction, l.spot_exponent),
            glm::vec4(l.spot_cutoff_rad, l.spot_cos_cutoff, l.spot_cos_inner, l.range),
        };
        for (const glm::vec4& row : rows) packed.insert(packed.end(), {row.x, row.y, row.z, row.w});
    }
    return packed;
}

LightUpload::LightUpload(const ShaderProgram& program, const VariantSpec& variant, const std::vector<EyeLight>& lights,
                         const GlLimits& limits)
    : program_(&program), variant_(&variant), lights_(lights), storage_(variant.storage) {
    const int count = static_cast<int>(lights.size());
    require_light_capacity(variant, count, limits);
    if (storage_ == LightStorage::uniform && count > 1)
        throw InputError(fmt::format("variant '{}' shades one light; the scene has {}", variant.id, count));
    switch (storage_) {
        case LightStorage::uniform:
        case LightStorage::uniform_array: break;
        case LightStorage::ubo:
        case LightStorage::ssbo: {
            // A zero-sized buffer cannot be bound: zero lights become one dark
            // directional light, which adds exactly nothing and divides by nothing.
            EyeLight dark;
            dark.position = glm::vec4(0, 0, 1, 0);
            const std::vector<float> packed = pack_lights(lights.empty() ? std::vector<EyeLight>{dark} : lights);
            buffer_ = generate<GlBuffer>(glGenBuffers);
            const GLenum target = storage_ == LightStorage::ubo ? GL_UNIFORM_BUFFER : GL_SHADER_STORAGE_BUFFER;
            glBindBuffer(target, buffer_.id());
            glBufferData(target, static_cast<GLsizeiptr>(packed.size() * sizeof(float)), packed.data(), GL_STATIC_DRAW);
            break;
        }
    }
}

void LightUpload::apply() const {
    const int count = static_cast<int>(lights_.size());
    set_uniform(*program_, "LightCount", glm::vec4(static_cast<float>(count)));
    if (storage_ == LightStorage::uniform && count == 1) set_struct(*program_, variant_->lights_name, lights_[0]);
    if (storage_ == LightStorage::uniform_array)
        for (int i = 0; i < count; ++i)
            set_struct(*program_, fmt::format("{}[{}]", variant_->lights_name, i), lights_[static_cast<std::size_t>(i)]);
}

void LightUpload::bind() const {
    if (storage_ == LightStorage::ubo) glBindBufferBase(GL_UNIFORM_BUFFER, 0, buffer_.id());
    if (storage_ == LightStorage::ssbo) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, 0, buffer_.id());
}

}  // namespace litbench
