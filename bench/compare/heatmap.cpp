#include "compare/heatmap.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "image/image.hpp"

namespace litbench {

namespace OIIO = OIIO_NAMESPACE;

HeatmapScale write_heatmap(const std::filesystem::path& file, const Image& a, const Image& b, double scale) {
    if (a.width != b.width || a.height != b.height || a.channels != b.channels)
        throw InputError("heatmap needs two images of the same shape");
    require_image_format(file);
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
    heat.specmod().attribute("litbench:scale", static_cast<float>(scale));
    heat.specmod().attribute("ImageDescription", fmt::format("abs difference, full colour = {:.3g}", scale));
    heat.set_write_format(OIIO::TypeDesc::UINT8);
    write_atomically(file, [&](const std::filesystem::path& temporary) {
        if (!heat.write(temporary.string())) throw InputError(fmt::format("{}: cannot write heatmap: {}", file.string(), heat.geterror()));
    });
    return {scale};
}

}  // namespace litbench
