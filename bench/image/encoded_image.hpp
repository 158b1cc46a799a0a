#pragma once
// 8-bit pixels that are already display-encoded, such as a window's contents
// (sRGB-encoded by the presenter). write_image encodes float linear light;
// this writes the bytes as they are, so nothing is encoded twice.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace litbench {

struct EncodedImage {
    int width = 0;
    int height = 0;
    int channels = 4;
    std::vector<std::uint8_t> pixels;  // width * height * channels, row 0 at the top
    std::map<std::string, std::string> metadata;  // written as the file's string attributes
};

// Through OpenImageIO and write_atomically, tagged sRGB. Only 8-bit lossless
// formats (.png), so the file holds exactly these bytes.
void write_encoded_image(const std::filesystem::path& file, const EncodedImage& image);

}  // namespace litbench
