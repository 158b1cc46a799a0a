#pragma once
// How one variant fares on one stress case: its image against the float64
// reference, and against itself with the first light moved by one ULP.
#include <cstdint>
#include <string>

#include "image/image.hpp"
#include "reference/reference_shading.hpp"
#include "spec/variant_spec.hpp"

namespace litbench {

enum class StressVerdict { robust, fragile, broken, skipped };

const char* to_string(StressVerdict verdict);

// Error of a tenth of full scale: about 25 8-bit steps, a visibly wrong
// colour (a dark cone centre, an extra toon band), not a rounding difference.
constexpr double broken_error = 0.1;

struct StressScore {
    std::string variant, stress_case;
    StressVerdict verdict = StressVerdict::skipped;
    std::string reason;  // why not robust, or why skipped
    int light_count = 0;
    std::uint64_t nan = 0, inf = 0;  // colour channels
    // |image - reference| / max(1, |reference|): absolute up to 1, relative
    // above, so intensities near FLT_MAX are judged like ordinary ones.
    double max_error = 0, p99_error = 0;
    int max_x = -1, max_y = -1;
    std::size_t hard_pixels = 0;  // over the tolerance, not on an edge
    std::size_t edge_pixels = 0;  // over it on a cone or band edge the reference puts a pixel away
    std::size_t jitter_changed = 0, jitter_off_edge = 0;
};

// `tolerance` bounds the error float arithmetic is allowed on this input.
StressScore score_stress_image(const Image& image, const Image& jittered, const ReferenceImage& reference,
                               const Tolerance& tolerance);

}  // namespace litbench
