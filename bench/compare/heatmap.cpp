#include "compare/heatmap.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

#include "core/error.hpp"
#include "image/encoded_image.hpp"
#include "image/image.hpp"

namespace litbench {

namespace OIIO = OIIO_NAMESPACE;

namespace {

// The colour bar beside the heatmap: a gap, the bar, its ticks and labels.
constexpr int bar_gap = 6, bar_width = 12, tick_length = 3, label_width = 38;
constexpr int bar_columns = bar_gap + bar_width + tick_length + label_width;
constexpr int label_font_size = 10;
constexpr int label_spacing = 12;  // pixels between labels, so they never overlap
// Cyan is not on the inferno map (black, purple, red, yellow, white).
constexpr std::array<float, 3> worst_mark_colour{0.0f, 1.0f, 1.0f};
constexpr std::array<float, 3> tick_colour{1.0f, 1.0f, 1.0f};
// Debian's fonts-dejavu-core; without it the bar keeps its ticks, unlabelled.
constexpr const char* label_font = "DejaVuSans";

int bar_row(double level, int height) { return static_cast<int>(std::lround((1.0 - level) * (height - 1))); }

// The levels to colour: the heatmap's, then the bar's (top = full colour)
// and a black label area.
std::vector<float> levels_with_bar(const Heatmap& heatmap) {
    const int width = heatmap.width + bar_columns;
    std::vector<float> levels(static_cast<std::size_t>(width) * static_cast<std::size_t>(heatmap.height), 0.0f);
    for (int y = 0; y < heatmap.height; ++y) {
        const std::size_t row = static_cast<std::size_t>(y) * static_cast<std::size_t>(width);
        for (int x = 0; x < heatmap.width; ++x)
            levels[row + static_cast<std::size_t>(x)] = static_cast<float>(
                heatmap_level(heatmap.difference[static_cast<std::size_t>(y) * static_cast<std::size_t>(heatmap.width) + static_cast<std::size_t>(x)]));
        const float bar_level = heatmap.height > 1 ? 1.0f - static_cast<float>(y) / static_cast<float>(heatmap.height - 1) : 1.0f;
        for (int x = heatmap.width + bar_gap; x < heatmap.width + bar_gap + bar_width; ++x) levels[row + static_cast<std::size_t>(x)] = bar_level;
    }
    return levels;
}

// A tick at each decade of the scale, labelled where there is room.
void draw_decades(OIIO::ImageBuf& heat, const Heatmap& heatmap) {
    const int tick_x = heatmap.width + bar_gap + bar_width;
    const int decades = static_cast<int>(std::lround(std::log10(heatmap_top / heatmap_floor)));
    int last_label = -label_spacing;
    for (int d = decades; d >= 0; --d) {
        const double value = heatmap_floor * std::pow(10.0, d);
        const int y = bar_row(heatmap_level(value), heatmap.height);
        OIIO::ImageBufAlgo::fill(heat, tick_colour, OIIO::ROI(tick_x, tick_x + tick_length, y, y + 1));
        if (y - last_label < label_spacing && d != 0) continue;
        const std::string label = d == decades ? fmt::format("{:g}", value) : fmt::format("1e{}", static_cast<int>(std::lround(std::log10(value))));
        if (!OIIO::ImageBufAlgo::render_text(heat, tick_x + tick_length + 2, std::clamp(y, 6, heatmap.height - 7), label, label_font_size,
                                             label_font, tick_colour, OIIO::ImageBufAlgo::TextAlignX::Left,
                                             OIIO::ImageBufAlgo::TextAlignY::Center)) {
            (void)heat.geterror();  // no font: ticks alone
            return;
        }
        last_label = y;
    }
}

void mark_worst_pixel(OIIO::ImageBuf& heat, const Heatmap& heatmap) {
    if (!heatmap.worst_boxed()) return;
    constexpr int r = 5;
    OIIO::ImageBufAlgo::render_box(heat, heatmap.worst_x - r, heatmap.worst_y - r, heatmap.worst_x + r, heatmap.worst_y + r, worst_mark_colour, false,
                                   OIIO::ROI(0, heatmap.width, 0, heatmap.height));
}

}  // namespace

double heatmap_level(double difference) {
    if (!(difference < heatmap_top)) return 1.0;  // over the top, or NaN
    if (difference <= heatmap_floor) return 0.0;
    return std::log10(difference / heatmap_floor) / std::log10(heatmap_top / heatmap_floor);
}

Heatmap difference_heatmap(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw InputError("heatmap needs two images of the same shape");
    Heatmap heatmap{.width = a.width, .height = a.height};
    heatmap.difference.resize(static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height));
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            float d = 0;
            for (int c = 0; c < std::min(a.channels, 3); ++c) {
                const float e = std::abs(a.at(x, y, c) - b.at(x, y, c));
                d = std::isnan(e) ? INFINITY : std::max(d, e);
            }
            if (d > heatmap.worst) {
                heatmap.worst = d;
                heatmap.worst_x = x;
                heatmap.worst_y = y;
            }
            heatmap.difference[static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) + static_cast<std::size_t>(x)] = d;
        }
    return heatmap;
}

bool Heatmap::worst_boxed() const { return heatmap_level(worst) > 0; }

void write_heatmap(const std::filesystem::path& file, const Heatmap& heatmap) {
    std::vector<float> levels = levels_with_bar(heatmap);
    const int width = heatmap.width + bar_columns;
    // Wrapping the pixels: ImageBuf::setpixel per pixel took most of a heatmap's time.
    const OIIO::ImageBuf level_image(OIIO::ImageSpec(width, heatmap.height, 1, OIIO::TypeDesc::FLOAT), levels.data());
    OIIO::ImageBuf heat = OIIO::ImageBufAlgo::color_map(level_image, 0, "inferno");
    if (heat.has_error()) throw DeviceError(fmt::format("OIIO color_map failed: {}", heat.geterror()));
    draw_decades(heat, heatmap);
    mark_worst_pixel(heat, heatmap);
    EncodedImage encoded{.width = width, .height = heatmap.height, .channels = heat.nchannels()};
    encoded.pixels.resize(levels.size() * static_cast<std::size_t>(encoded.channels));
    heat.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, encoded.pixels.data());
    const std::string scale = fmt::format("log10, black <= {:g}, full colour >= {:g}", heatmap_floor, heatmap_top);
    encoded.metadata = {{"litbench:scale", scale},
                        {"litbench:worst", fmt::format("{:.6g}", heatmap.worst)},
                        {"litbench:worst_pixel", fmt::format("{},{}", heatmap.worst_x, heatmap.worst_y)},
                        {"ImageDescription", fmt::format("abs difference, {}; worst {:.3g} at ({}, {})", scale, heatmap.worst,
                                                         heatmap.worst_x, heatmap.worst_y)}};
    write_encoded_image(file, encoded);
}

}  // namespace litbench
