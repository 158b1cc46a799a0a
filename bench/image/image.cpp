#include "image/image.hpp"

#include <algorithm>
#include <cmath>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace litbench {
namespace {

namespace OIIO = OIIO_NAMESPACE;

bool is_8bit_format(const std::filesystem::path& file) {
    std::string ext = file.extension().string();
    std::ranges::transform(ext, ext.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return ext == ".png" || ext == ".jpg" || ext == ".jpeg" || ext == ".bmp" || ext == ".tga";
}

}  // namespace

float srgb_encode(float linear) {
    const float c = std::clamp(linear, 0.0f, 1.0f);
    return c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f;
}

float srgb_decode(float encoded) {
    return encoded <= 0.04045f ? encoded / 12.92f : std::pow((encoded + 0.055f) / 1.055f, 2.4f);
}

void require_image_format(const std::filesystem::path& file) {
    const std::string ext = file.extension().string();
    if (ext.empty()) throw InputError(fmt::format("{}: no file extension to pick the image format (.exr, .png)", file.string()));
    // OpenImageIO picks the writer from the extension and gives no reason when none matches.
    if (OIIO::ImageOutput::create(file.string()) == nullptr) {
        OIIO::geterror();  // consumed, or it lingers for the next caller
        throw InputError(fmt::format("{}: no image format writes '{}'; use .exr (float) or .png (8-bit sRGB); "
                                     "OpenImageIO also knows {}",
                                     file.string(), ext, OIIO::get_string_attribute("extension_list")));
    }
}

void write_image(const std::filesystem::path& file, const Image& image) {
    const bool eight_bit = is_8bit_format(file);
    require_image_format(file);
    OIIO::ImageSpec spec(image.width, image.height, image.channels, OIIO::TypeDesc::FLOAT);
    OIIO::ImageBuf buffer(spec);
    std::vector<float> pixels = image.pixels;
    if (eight_bit) {
        // Colour channels are sRGB-encoded for display; alpha stays linear.
        for (std::size_t i = 0; i < pixels.size(); ++i)
            if (i % static_cast<std::size_t>(image.channels) < 3) pixels[i] = srgb_encode(pixels[i]);
    }
    buffer.set_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, pixels.data());
    buffer.set_write_format(eight_bit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT);
    buffer.specmod().attribute("oiio:ColorSpace", eight_bit ? "sRGB" : "Linear");
    // zlib's fastest level: a run writes three images per case, and the
    // default level took 0.2 s per 800x600 PNG for files only 29% smaller.
    if (file.extension() == ".png") buffer.specmod().attribute("png:compressionLevel", 1);
    write_atomically(file, [&](const std::filesystem::path& temporary) {
        if (!buffer.write(temporary.string()))
            throw InputError(fmt::format("{}: cannot write image: {}", file.string(), buffer.geterror()));
    });
}

Image read_image(const std::filesystem::path& file) {
    OIIO::ImageBuf buffer(file.string());
    if (!buffer.read(0, 0, true, OIIO::TypeDesc::FLOAT))
        throw InputError(fmt::format("{}: cannot read image: {}", file.string(), buffer.geterror()));
    Image image;
    image.width = buffer.spec().width;
    image.height = buffer.spec().height;
    image.channels = buffer.spec().nchannels;
    image.pixels.resize(static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) *
                        static_cast<std::size_t>(image.channels));
    buffer.get_pixels(OIIO::ROI::All(), OIIO::TypeDesc::FLOAT, image.pixels.data());
    return image;
}

}  // namespace litbench
