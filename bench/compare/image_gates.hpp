#pragma once
// Gates every image passes before any comparison: finite everywhere (counted
// per channel with OIIO's computePixelStats, since OIIO 2.4's compare() does
// not count NaN pixels as failures) and not one constant colour.
#include <array>
#include <cstdint>
#include <string>

#include "image/image.hpp"

namespace litbench {

struct ImageGates {
    std::array<std::uint64_t, 4> nan_count{};
    std::array<std::uint64_t, 4> inf_count{};
    bool constant = false;
    bool pass = false;
    std::string reason;
};

ImageGates gate_image(const Image& image, bool may_be_blank);

}  // namespace litbench
