#include "compare/heatmap.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

#include "core/error.hpp"
#include "image/encoded_image.hpp"
#include "image/image.hpp"

namespace litbench {

namespace OIIO = OIIO_NAMESPACE;

Heatmap difference_heatmap(const Image& a, const Image& b, double scale) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw InputError("heatmap needs two images of the same shape");
    Heatmap heatmap{.width = a.width, .height = a.height};
    heatmap.difference.resize(static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height));
    double largest = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            float d = 0;
            for (int c = 0; c < std::min(a.channels, 3); ++c) {
                const float e = std::abs(a.at(x, y, c) - b.at(x, y, c));
                d = std::isnan(e) ? INFINITY : std::max(d, e);
            }
            largest = std::max(largest, static_cast<double>(d));
            heatmap.difference[static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) + static_cast<std::size_t>(x)] = d;
        }
    heatmap.scale = scale > 0 ? scale : std::max(std::isfinite(largest) ? largest : 1.0, 1e-7);
    return heatmap;
}

void write_heatmap(const std::filesystem::path& file, const Heatmap& heatmap) {
    std::vector<float> normalised_pixels(heatmap.difference.size());
    for (std::size_t i = 0; i < normalised_pixels.size(); ++i)
        normalised_pixels[i] = std::clamp(heatmap.difference[i] / static_cast<float>(heatmap.scale), 0.0f, 1.0f);
    // Wrapping the pixels: ImageBuf::setpixel per pixel took most of a heatmap's time.
    const OIIO::ImageBuf normalised(OIIO::ImageSpec(heatmap.width, heatmap.height, 1, OIIO::TypeDesc::FLOAT), normalised_pixels.data());
    OIIO::ImageBuf heat = OIIO::ImageBufAlgo::color_map(normalised, 0, "inferno");
    if (heat.has_error()) throw DeviceError(fmt::format("OIIO color_map failed: {}", heat.geterror()));
    EncodedImage encoded{.width = heatmap.width, .height = heatmap.height, .channels = heat.nchannels()};
    encoded.pixels.resize(normalised_pixels.size() * static_cast<std::size_t>(encoded.channels));
    heat.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, encoded.pixels.data());
    encoded.metadata = {{"litbench:scale", fmt::format("{:.6g}", heatmap.scale)},
                        {"ImageDescription", fmt::format("abs difference, full colour = {:.3g}", heatmap.scale)}};
    write_encoded_image(file, encoded);
}

HeatmapScale write_heatmap(const std::filesystem::path& file, const Image& a, const Image& b, double scale) {
    const Heatmap heatmap = difference_heatmap(a, b, scale);
    write_heatmap(file, heatmap);
    return {heatmap.scale};
}

}  // namespace litbench
