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

HeatmapScale write_heatmap(const std::filesystem::path& file, const Image& a, const Image& b, double scale) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw InputError("heatmap needs two images of the same shape");
    std::vector<float> difference(static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height));
    double largest = 0;
    for (int y = 0; y < a.height; ++y)
        for (int x = 0; x < a.width; ++x) {
            float d = 0;
            for (int c = 0; c < std::min(a.channels, 3); ++c) {
                const float e = std::abs(a.at(x, y, c) - b.at(x, y, c));
                d = std::isnan(e) ? INFINITY : std::max(d, e);
            }
            largest = std::max(largest, static_cast<double>(d));
            difference[static_cast<std::size_t>(y) * static_cast<std::size_t>(a.width) + static_cast<std::size_t>(x)] = d;
        }
    if (scale <= 0) scale = std::max(std::isfinite(largest) ? largest : 1.0, 1e-7);
    for (float& d : difference) d = std::clamp(d / static_cast<float>(scale), 0.0f, 1.0f);
    // Wrapping the pixels: ImageBuf::setpixel per pixel took most of a heatmap's time.
    const OIIO::ImageBuf normalised(OIIO::ImageSpec(a.width, a.height, 1, OIIO::TypeDesc::FLOAT), difference.data());
    OIIO::ImageBuf heat = OIIO::ImageBufAlgo::color_map(normalised, 0, "inferno");
    if (heat.has_error()) throw DeviceError(fmt::format("OIIO color_map failed: {}", heat.geterror()));
    EncodedImage encoded{.width = a.width, .height = a.height, .channels = heat.nchannels()};
    encoded.pixels.resize(static_cast<std::size_t>(a.width) * static_cast<std::size_t>(a.height) * static_cast<std::size_t>(encoded.channels));
    heat.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, encoded.pixels.data());
    encoded.metadata = {{"litbench:scale", fmt::format("{:.6g}", scale)},
                        {"ImageDescription", fmt::format("abs difference, full colour = {:.3g}", scale)}};
    write_encoded_image(file, encoded);
    return {scale};
}

}  // namespace litbench
