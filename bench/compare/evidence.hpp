#pragma once
// What check, stress and run write for a person to look at, one way for all
// three: a case's frame as PNG (for display) and EXR (exact floats), and a
// heatmap of its difference from another image. Heatmaps compare only at
// one scale, so the scale is in the name as well as in the metadata.
#include <filesystem>
#include <string>

#include "image/image.hpp"

namespace litbench {

// <folder>/<stem>.png and <folder>/<stem>.exr.
void write_case_images(const std::filesystem::path& folder, const std::string& stem, const Image& image);

// <folder>/<stem>--vs--<other>.heat-<scale>.png, the scale being the pair's
// largest difference (compare/heatmap.hpp); returns the path.
std::filesystem::path write_difference_heatmap(const std::filesystem::path& folder, const std::string& stem,
                                               const std::string& other, const Image& image, const Image& against);

}  // namespace litbench
