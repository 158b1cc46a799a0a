#include "results/readable.hpp"

#include <cmath>

#include <fmt/core.h>

namespace litbench {

std::string readable(double value) {
    if (value == 0 || !std::isfinite(value) || (std::abs(value) >= 1e-3 && std::abs(value) < 1e6)) return fmt::format("{:.3g}", value);
    const int exponent = static_cast<int>(std::floor(std::log10(std::abs(value))));
    return fmt::format("{:.3g}×10^{}", value / std::pow(10.0, exponent), exponent);
}

}  // namespace litbench
