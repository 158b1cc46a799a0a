#pragma once
// Light values into whichever storage the variant declares: the lecture's
// struct uniforms (`Light.Position`, `lights[i].La`), a std140 UBO or a std430
// SSBO of PackedLight (shaders/lights/packed_light.glsl).
#include <string>
#include <vector>

#include "gl/context.hpp"
#include "gl/objects.hpp"
#include "program/program.hpp"
#include "scene/scene.hpp"
#include "spec/variant_spec.hpp"

namespace litbench {

// The uniform vec4s a light array may take on this device: the largest array
// (array-max) is this over vec4s_per_light, so it differs between drivers.
int light_array_vec4s(const GlLimits& limits);
// How many lights `variant` can hold on this device, from the GL limits.
int light_capacity(const VariantSpec& variant, const GlLimits& limits);
// InputError naming the storage and its limit when `count` does not fit:
// checked before compiling, so an oversized array is never a GL error.
void require_light_capacity(const VariantSpec& variant, int count, const GlLimits& limits);

class LightUpload {
public:
    LightUpload(const ShaderProgram& program, const VariantSpec& variant, const std::vector<EyeLight>& lights,
                const GlLimits& limits);
    void apply() const;  // uniform storages: write the values into the program
    void bind() const;   // buffer storages: attach to binding 0

private:
    const ShaderProgram* program_;
    const VariantSpec* variant_;
    std::vector<EyeLight> lights_;
    LightStorage storage_;
    GlBuffer buffer_;
};

// The scene's lights as `variant` reads them: eye space, or for world-space
// variants float world coordinates taken relative to the float camera.
std::vector<EyeLight> shader_lights(const VariantSpec& variant, const Scene& scene);

// Seven vec4s, identical under std140 and std430.
std::vector<float> pack_lights(const std::vector<EyeLight>& lights);

}  // namespace litbench
