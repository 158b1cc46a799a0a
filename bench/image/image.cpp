#include "image/image.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cmath>

#include <OpenImageIO/imagebuf.h>
#include <OpenImageIO/imageio.h>
#include <fmt/core.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "image/encoded_image.hpp"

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

namespace {

// 8-bit sRGB codes by table: the code whose interval holds the linear value.
// The same codes as rounding srgb_encode(v) * 255, without a pow per channel
// (that was half of an 800x600 PNG's time).
std::uint8_t srgb_code(float linear) {
    static const std::array<float, 255> thresholds = [] {
        std::array<float, 255> t{};
        for (std::size_t k = 0; k < t.size(); ++k) t[k] = srgb_decode((static_cast<float>(k) + 0.5f) / 255.0f);
        return t;
    }();
    if (!(linear > 0)) return 0;  // NaN too
    return static_cast<std::uint8_t>(std::upper_bound(thresholds.begin(), thresholds.end(), linear) - thresholds.begin());
}

std::vector<std::uint8_t> display_codes(const Image& image) {
    std::vector<std::uint8_t> codes(image.pixels.size());
    // Colour channels are sRGB-encoded for display; alpha stays linear.
    for (std::size_t i = 0; i < codes.size(); ++i)
        codes[i] = i % static_cast<std::size_t>(image.channels) < 3
                       ? srgb_code(image.pixels[i])
                       : static_cast<std::uint8_t>(std::lround(std::clamp(image.pixels[i], 0.0f, 1.0f) * 255));
    return codes;
}

OIIO::ImageBuf image_buffer(const Image& image, bool eight_bit) {
    const OIIO::TypeDesc type = eight_bit ? OIIO::TypeDesc::UINT8 : OIIO::TypeDesc::FLOAT;
    OIIO::ImageBuf buffer(OIIO::ImageSpec(image.width, image.height, image.channels, type));
    if (eight_bit)
        buffer.set_pixels(OIIO::ROI::All(), type, display_codes(image).data());
    else
        buffer.set_pixels(OIIO::ROI::All(), type, image.pixels.data());
    buffer.specmod().attribute("oiio:ColorSpace", eight_bit ? "sRGB" : "Linear");
    return buffer;
}

}  // namespace

void write_image(const std::filesystem::path& file, const Image& image) {
    const bool eight_bit = is_8bit_format(file);
    if (eight_bit && file.extension() == ".png")
        return write_encoded_image(file, {.width = image.width, .height = image.height, .channels = image.channels,
                                          .pixels = display_codes(image)});
    require_image_format(file);
    OIIO::ImageBuf buffer = image_buffer(image, eight_bit);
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
