#pragma once
// The float64 oracle: the same lighting formulas the GLSL pieces declare
// (their `litbench-reference` terms), evaluated in double at each pixel's
// G-buffer inputs with the float uniforms the GPU received. Free of
// rasterisation differences, so any error is the shader's arithmetic (or,
// for per-vertex variants, their interpolation).
#include <map>
#include <string>
#include <vector>

#include "image/image.hpp"
#include "program/program.hpp"
#include "reference/gbuffer.hpp"

namespace litbench {

struct ReferenceModel {
    std::string model = "phong_sum";  // phong_sum | spot | toon | scene (spot cones and attenuation where the scene's lights have them)
    std::string spot = "hard";        // hard | soft (the cone of model=spot)
    std::string specular = "blinn";   // blinn | phong | blinn4
    std::string attenuation = "none";  // none | quadratic | windowed
    std::string fog = "none";          // none | linear_z | linear_radial | exp | exp2 | scene (linear_z if the scene has fog)
    std::string sides = "one";         // one | two (back faces shaded with the normal flipped)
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
