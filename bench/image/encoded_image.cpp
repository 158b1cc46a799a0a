#include "image/encoded_image.hpp"

#include <algorithm>
#include <cctype>

#include <OpenImageIO/imagebuf.h>
#include <fmt/core.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace litbench {

namespace OIIO = OIIO_NAMESPACE;

void write_encoded_image(const std::filesystem::path& file, const EncodedImage& image) {
    std::string ext = file.extension().string();
    std::ranges::transform(ext, ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    if (ext != ".png")
        throw InputError(fmt::format("{}: 8-bit display pixels are written as .png (lossless, no re-encoding)", file.string()));
    const std::size_t expected = static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                                 static_cast<std::size_t>(image.channels);
    if (image.width <= 0 || image.height <= 0 || image.pixels.size() != expected)
        throw DeviceError(fmt::format("{}: {}x{}x{} image holds {} bytes", file.string(), image.width, image.height,
                                      image.channels, image.pixels.size()));
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::UINT8);
    spec.attribute("oiio:ColorSpace", "sRGB");
    for (const auto& [name, value] : image.metadata) spec.attribute(name, value);
    // zlib's fastest level and no row filter: a run writes two PNGs per case;
    // at 800x600 the defaults took 22 ms a file, these 10 ms, for files 35%
    // larger (the default zlib level had taken 0.2 s for files 29% smaller).
    spec.attribute("png:compressionLevel", 1);
    spec.attribute("png:filter", 8);  // PNG_FILTER_NONE
    OIIO::ImageBuf buffer(spec);
    buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::UINT8, image.pixels.data());
    write_atomically(file, [&](const std::filesystem::path& temporary) {
        if (!buffer.write(temporary.string()))
            throw InputError(fmt::format("{}: cannot write image: {}", file.string(), buffer.geterror()));
    });
}

}  // namespace litbench
