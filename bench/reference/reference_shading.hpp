#pragma once
// The float64 oracle: the same lighting formulas the GLSL pieces declare
// (their `litbench-reference` terms), evaluated in double at each pixel's
// G-buffer inputs with the float uniforms the GPU received. Free of
// rasterisation differences, so any error is the shader's arithmetic (or,
// for per-vertex variants, their interpolation).
#include <map>
#include <string>
#include <vector>

#include "core/name_table.hpp"
#include "image/image.hpp"
#include "program/program.hpp"
#include "reference/gbuffer.hpp"

namespace litbench {

// The formulas a program's pieces declare (`// litbench-reference: key=value`):
// each key is one of these enums, read through its name table.
enum class ShadingModel {
    phong_sum,  // ambient, diffuse and specular summed over the lights
    spot,       // phong_sum inside each light's cone
    toon,       // banded diffuse, no specular
    scene,      // spot cones and attenuation where the scene's lights have them
};
enum class SpotEdge { hard, soft };  // of model=spot's cone
enum class SpecularModel { blinn, phong, blinn4 };
enum class Attenuation { none, quadratic, windowed };
enum class FogModel { none, linear_z, linear_radial, exp, exp2, scene };  // scene: linear_z if the scene has fog
enum class ShadedSides { one, two };  // two: back faces shaded with the normal flipped

inline constexpr NamedValue<ShadingModel> shading_model_names[] = {
    {ShadingModel::phong_sum, "phong_sum"}, {ShadingModel::spot, "spot"}, {ShadingModel::toon, "toon"}, {ShadingModel::scene, "scene"}};
inline constexpr NamedValue<SpotEdge> spot_edge_names[] = {{SpotEdge::hard, "hard"}, {SpotEdge::soft, "soft"}};
inline constexpr NamedValue<SpecularModel> specular_model_names[] = {
    {SpecularModel::blinn, "blinn"}, {SpecularModel::phong, "phong"}, {SpecularModel::blinn4, "blinn4"}};
inline constexpr NamedValue<Attenuation> attenuation_names[] = {
    {Attenuation::none, "none"}, {Attenuation::quadratic, "quadratic"}, {Attenuation::windowed, "windowed"}};
inline constexpr NamedValue<FogModel> fog_model_names[] = {
    {FogModel::none, "none"}, {FogModel::linear_z, "linear_z"}, {FogModel::linear_radial, "linear_radial"},
    {FogModel::exp, "exp"},   {FogModel::exp2, "exp2"},         {FogModel::scene, "scene"}};
inline constexpr NamedValue<ShadedSides> shaded_sides_names[] = {{ShadedSides::one, "one"}, {ShadedSides::two, "two"}};

struct ReferenceModel {
    ShadingModel model = ShadingModel::phong_sum;
    SpotEdge spot = SpotEdge::hard;
    SpecularModel specular = SpecularModel::blinn;
    Attenuation attenuation = Attenuation::none;
    FogModel fog = FogModel::none;
    ShadedSides sides = ShadedSides::one;
    int toon_levels = 4;

    std::string key() const;  // identifies the formulas, for caching reference images
};

// From the program's terms and defines; InputError for a term litbench does not implement.
ReferenceModel reference_model(const ProgramSources& sources, const Defines& defines);

struct ReferenceImage {
    int width = 0, height = 0;
    std::vector<double> rgb;  // 3 per pixel, row 0 at the top
};

ReferenceImage reference_image(const GBuffer& gbuffer, const Scene& scene, const ReferenceModel& model);
// Rounded to a float RGBA image (alpha 1), for heatmaps and image files.
Image to_image(const ReferenceImage& reference);

struct ReferenceError {
    double max_abs = 0;
    int max_x = -1, max_y = -1;
    double mean_abs = 0, rms = 0, psnr_db = 0, p99_abs = 0;
    std::size_t nonfinite = 0;  // NaN or Inf channels in the image (counted as infinite error)
};

ReferenceError reference_error(const Image& image, const ReferenceImage& reference);

}  // namespace litbench
