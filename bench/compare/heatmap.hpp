#pragma once
// Absolute-difference heatmaps for people: the largest channel difference per
// pixel through OIIO's "inferno" colour map, on one logarithmic scale shared
// by every heatmap litbench draws (check, stress, run --images, diff), so that
// two heatmaps compare by colour. Each PNG carries its colour bar (decades,
// labelled where the font is installed) and a cyan box around its worst pixel.
#include <filesystem>
#include <vector>

#include "image/image.hpp"

namespace litbench {

// Black is a difference of at most heatmap_floor: the float32 rounding step
// at 1 (2^-23 = 1.2e-7), below which "identical by math" variants differ by
// rounding alone. Full colour is heatmap_top, a full-range colour error, or
// a difference that is not finite. The decades in between are evenly spaced.
inline constexpr double heatmap_floor = 1e-7;
inline constexpr double heatmap_top = 1.0;

// Where a difference sits on the shared scale: 0 at or below the floor, 1 at
// or above the top (or not finite).
double heatmap_level(double difference);

// The largest channel difference per pixel (NaN as infinite), row 0 at the
// top, and the worst pixel (the first of the largest).
struct Heatmap {
    int width = 0, height = 0;
    std::vector<float> difference;
    double worst = 0;
    int worst_x = 0, worst_y = 0;
    bool worst_boxed() const;  // write_heatmap boxes the worst pixel only where it is over the floor: a box round black points at nothing
};

Heatmap difference_heatmap(const Image& a, const Image& b);

// `file` is a .png (colours for display, stored exactly): the heatmap, then
// its colour bar to the right. The scale and the worst pixel are in the
// file's metadata ("litbench:scale", "litbench:worst", "litbench:worst_pixel").
void write_heatmap(const std::filesystem::path& file, const Heatmap& heatmap);

}  // namespace litbench
