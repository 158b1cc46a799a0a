#pragma once
// What check, stress and run write for a person to look at, one way for all
// three: a case's frame as PNG (for display) and EXR (exact floats), and a
// heatmap of its difference from another image, on the scale every heatmap
// shares (compare/heatmap.hpp), its worst difference in the name.
#include <filesystem>
#include <string>

#include "image/image.hpp"

namespace litbench {

// <folder>/<stem>.png and <folder>/<stem>.exr.
void write_case_images(const std::filesystem::path& folder, const std::string& stem, const Image& image);

// <folder>/<stem>--vs--<other>.heat-<worst>.png, <worst> being the pair's
// largest difference; returns the path.
std::filesystem::path write_difference_heatmap(const std::filesystem::path& folder, const std::string& stem,
                                               const std::string& other, const Image& image, const Image& against);

}  // namespace litbench
