#include "compare/image_gates.hpp"

#include <OpenImageIO/imagebufalgo.h>
#include <fmt/core.h>

namespace litbench {

namespace OIIO = OIIO_NAMESPACE;

namespace {

OIIO::ImageBuf to_imagebuf(const Image& image) {
    OIIO::ImageBuf buffer(OIIO::ImageSpec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT));
    buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
    return buffer;
}

}  // namespace

ImageGates gate_image(const Image& image, bool may_be_blank) {
    ImageGates g;
    const auto stats = OIIO::ImageBufAlgo::computePixelStats(to_imagebuf(image));
    std::uint64_t nonfinite = 0;
    for (int c = 0; c < image.channels && c < 4; ++c) {
        g.nan_count[static_cast<std::size_t>(c)] = stats.nancount[static_cast<std::size_t>(c)];
        g.inf_count[static_cast<std::size_t>(c)] = stats.infcount[static_cast<std::size_t>(c)];
        nonfinite += stats.nancount[static_cast<std::size_t>(c)] + stats.infcount[static_cast<std::size_t>(c)];
    }
    g.constant = true;
    for (int c = 0; c < image.channels; ++c)
        g.constant &= stats.min[static_cast<std::size_t>(c)] == stats.max[static_cast<std::size_t>(c)];
    if (nonfinite > 0)
        g.reason = fmt::format("{} NaN and {} Inf values (R,G,B: NaN {},{},{})", stats.nancount[0] + stats.nancount[1] + stats.nancount[2],
                               stats.infcount[0] + stats.infcount[1] + stats.infcount[2], stats.nancount[0], stats.nancount[1],
                               stats.nancount[2]);
    else if (g.constant && !may_be_blank)
        g.reason = "image is one constant colour";
    g.pass = g.reason.empty();
    return g;
}

}  // namespace litbench
