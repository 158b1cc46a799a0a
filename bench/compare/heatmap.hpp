#pragma once
// Absolute-difference heatmaps for people: the largest channel difference per
// pixel, divided by `scale`, through OIIO's "inferno" colour map.
#include <filesystem>
#include <vector>

#include "image/image.hpp"

namespace litbench {

struct HeatmapScale {
    double scale;  // the difference drawn at the top of the colour map
};

// The largest channel difference per pixel (NaN as infinite), row 0 at the
// top, and the scale it is drawn at.
struct Heatmap {
    int width = 0, height = 0;
    std::vector<float> difference;
    double scale = 0;
};

// scale <= 0: the pair's own largest difference (at least 1e-7; 1 where
// that is not finite).
Heatmap difference_heatmap(const Image& a, const Image& b, double scale = 0);

// The scale is written into the file's metadata ("litbench:scale"). `file`
// is a .png: the colours are for display, stored exactly.
void write_heatmap(const std::filesystem::path& file, const Heatmap& heatmap);
HeatmapScale write_heatmap(const std::filesystem::path& file, const Image& a, const Image& b, double scale = 0);

}  // namespace litbench
