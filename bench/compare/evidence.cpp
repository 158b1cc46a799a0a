#include "compare/evidence.hpp"

#include <fmt/core.h>

#include "compare/heatmap.hpp"

namespace litbench {

void write_case_images(const std::filesystem::path& folder, const std::string& stem, const Image& image) {
    write_image(folder / (stem + ".png"), image);
    write_image(folder / (stem + ".exr"), image);
}

std::filesystem::path write_difference_heatmap(const std::filesystem::path& folder, const std::string& stem,
                                               const std::string& other, const Image& image, const Image& against) {
    const Heatmap heatmap = difference_heatmap(image, against);
    const std::filesystem::path file = folder / fmt::format("{}--vs--{}.heat-{:.1e}.png", stem, other, heatmap.worst);
    write_heatmap(file, heatmap);
    return file;
}

}  // namespace litbench
