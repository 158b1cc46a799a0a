#pragma once
// Absolute-difference heatmaps for people: the largest channel difference per
// pixel, divided by `scale`, through OIIO's "inferno" colour map.
#include <filesystem>

#include "image/image.hpp"

namespace litbench {

struct HeatmapScale {
    double scale;  // the difference drawn at the top of the colour map
};

// scale <= 0: the pair's own maximum difference (at least 1e-7). The scale is
// written into the file's metadata ("litbench:scale") and returned. `file`
// is a .png: the colours are for display, stored exactly.
HeatmapScale write_heatmap(const std::filesystem::path& file, const Image& a, const Image& b, double scale = 0);

}  // namespace litbench
