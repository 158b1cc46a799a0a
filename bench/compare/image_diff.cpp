#include "compare/image_diff.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

constexpr int colour_channels = 3;

void require_same_shape(const Image& a, const Image& b) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw InputError(fmt::format("images differ in shape: {}x{}x{} vs {}x{}x{}", a.width, a.height, a.channels, b.width,
                                     b.height, b.channels));
    if (a.channels < colour_channels) throw InputError(fmt::format("images have {} channels; need RGB", a.channels));
}

// The value lies within the range the other image spans over the 3x3
// neighbourhood: an edge that moved by a pixel, not a new value (a dark pixel
// in a bright cone centre spans no neighbour's range and still fails).
bool within_neighbour_range(const Image& other, int x, int y, int c, float value, double max_abs) {
    float lo = other.at(x, y, c), hi = lo;
    for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
            const int nx = x + dx, ny = y + dy;
            if (nx < 0 || ny < 0 || nx >= other.width || ny >= other.height) continue;
            lo = std::min(lo, other.at(nx, ny, c));
            hi = std::max(hi, other.at(nx, ny, c));
        }
    return value >= lo - max_abs && value <= hi + max_abs;
}

bool is_edge_pixel(const Image& a, const Image& b, int x, int y, double max_abs) {
    for (int c = 0; c < colour_channels; ++c)
        if (!(within_neighbour_range(b, x, y, c, a.at(x, y, c), max_abs) &&
              within_neighbour_range(a, x, y, c, b.at(x, y, c), max_abs)))
            return false;
    return true;
}

}  // namespace

PixelDiff diff_images(const Image& a, const Image& b, double threshold) {
    require_same_shape(a, b);
    PixelDiff d;
    d.pixels = static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height);
    double sum = 0, sum_sq = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool over = false;
            for (int c = 0; c < colour_channels; ++c) {
                // NaN compares false everywhere: count it as the largest possible error.
                double e = std::abs(static_cast<double>(a.at(x, y, c)) - b.at(x, y, c));
                if (std::isnan(e)) e = std::numeric_limits<double>::infinity();
                sum += e;
                sum_sq += e * e;
                over |= e > threshold;
                if (e > d.max_abs || d.max_x < 0) d.max_abs = e, d.max_x = x, d.max_y = y, d.max_channel = c;
            }
            d.pixels_over += over;
        }
    const double n = static_cast<double>(d.pixels) * colour_channels;
    d.mean_abs = sum / n;
    d.rms = std::sqrt(sum_sq / n);
    d.psnr_db = d.rms > 0 ? -20.0 * std::log10(d.rms) : std::numeric_limits<double>::infinity();
    return d;
}

PairVerdict check_identical(const Image& a, const Image& b, const Tolerance& tolerance) {
    PairVerdict v;
    v.diff = diff_images(a, b, tolerance.max_abs);
    std::size_t hard = 0;
    int hard_x = -1, hard_y = -1;
    double sum_outside_edges = 0;  // edge pixels carry a whole band step: keep them out of the mean
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            bool over = false;
            double sum = 0, worst = 0;
            for (int c = 0; c < colour_channels; ++c) {
                double e = std::abs(static_cast<double>(a.at(x, y, c)) - b.at(x, y, c));
                if (std::isnan(e)) e = std::numeric_limits<double>::infinity();
                over |= !(e <= tolerance.max_abs);
                sum += e;
                worst = std::max(worst, e);
            }
            if (over && tolerance.edge_fraction > 0 && is_edge_pixel(a, b, x, y, tolerance.max_abs)) {
                ++v.edge_pixels;
                continue;
            }
            if (over && hard++ == 0) hard_x = x, hard_y = y;
            if (over) v.hard_max_abs = std::max(v.hard_max_abs, worst);
            sum_outside_edges += sum;
        }
    v.hard_pixels = hard;
    const double allowed_edges = tolerance.edge_fraction * static_cast<double>(v.diff.pixels);
    const double mean = sum_outside_edges / (static_cast<double>(v.diff.pixels - v.edge_pixels) * colour_channels);
    if (hard > 0)
        v.reason = fmt::format("{} pixels over max_abs {:.3g} (first at {},{}; worst {:.3g} at {},{} channel {})", hard,
                               tolerance.max_abs, hard_x, hard_y, v.diff.max_abs, v.diff.max_x, v.diff.max_y, v.diff.max_channel);
    else if (static_cast<double>(v.edge_pixels) > allowed_edges)
        v.reason = fmt::format("{} edge pixels exceed the allowance of {:.0f} ({:.2g}% of pixels)", v.edge_pixels,
                               allowed_edges, tolerance.edge_fraction * 100);
    else if (!(mean <= tolerance.mean_abs))
        v.reason = fmt::format("mean abs error {:.3g} over {:.3g}", mean, tolerance.mean_abs);
    v.pass = v.reason.empty();
    return v;
}

PairVerdict check_must_differ(const Image& a, const Image& b) {
    PairVerdict v;
    v.diff = diff_images(a, b, must_differ_threshold);
    v.pass = v.diff.max_abs > must_differ_threshold;
    if (!v.pass)
        v.reason = fmt::format("images never differ by more than 2/255 (max {:.3g}): both names may run the same shader",
                               v.diff.max_abs);
    return v;
}

}  // namespace litbench
