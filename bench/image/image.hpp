#pragma once
// Float RGBA images, row 0 at the top, linear light. Files go through
// OpenImageIO; the extension picks the format (.exr float linear, .png 8-bit
// sRGB-encoded), and every write goes to a temporary name that is then renamed.
#include <filesystem>
#include <vector>

namespace litbench {

struct Image {
    int width = 0;
    int height = 0;
    int channels = 4;
    std::vector<float> pixels;  // width * height * channels

    float& at(int x, int y, int c) { return pixels[index(x, y, c)]; }
    float at(int x, int y, int c) const { return pixels[index(x, y, c)]; }

private:
    std::size_t index(int x, int y, int c) const {
        return (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                   static_cast<std::size_t>(channels) +
               static_cast<std::size_t>(c);
    }
};

// InputError naming the formats when no OpenImageIO writer takes `file`'s extension.
void require_image_format(const std::filesystem::path& file);
void write_image(const std::filesystem::path& file, const Image& image);
Image read_image(const std::filesystem::path& file);

float srgb_encode(float linear);
float srgb_decode(float encoded);

}  // namespace litbench
