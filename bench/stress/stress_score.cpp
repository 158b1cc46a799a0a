#include "stress/stress_score.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/core.h>

#include "compare/image_diff.hpp"
#include "compare/image_gates.hpp"

namespace litbench {
namespace {

double scale_of(double reference) { return std::max(1.0, std::abs(reference)); }

// Both images over the reference's scale: the error rule above becomes a
// plain absolute difference, so the ordinary comparisons apply.
struct ScaledImages {
    Image image, jittered, reference;
    ReferenceImage reference_values;
};

ScaledImages scale(const Image& image, const Image& jittered, const ReferenceImage& reference) {
    ScaledImages s{image, jittered, image, reference};
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 3; ++c) {
                const std::size_t i = (static_cast<std::size_t>(y) * image.width + x) * 3 + static_cast<std::size_t>(c);
                const double r = reference.rgb[i], k = scale_of(r);
                s.image.at(x, y, c) = static_cast<float>(image.at(x, y, c) / k);
                s.jittered.at(x, y, c) = static_cast<float>(jittered.at(x, y, c) / k);
                s.reference.at(x, y, c) = static_cast<float>(r / k);
                s.reference_values.rgb[i] = r / k;
            }
    return s;
}

void judge(StressScore& s, const PairVerdict& against_reference, const Tolerance& tolerance) {
    if (s.nan + s.inf > 0) {
        s.verdict = StressVerdict::broken;
        s.reason = fmt::format("{} NaN and {} Inf channels", s.nan, s.inf);
    } else if (against_reference.hard_max_abs > std::max(broken_error, tolerance.max_abs)) {
        s.verdict = StressVerdict::broken;
        s.reason = fmt::format("{} pixels outside the tolerance, the worst off by {:.3g}", s.hard_pixels,
                               against_reference.hard_max_abs);
    } else if (!against_reference.pass) {
        s.verdict = StressVerdict::fragile;
        s.reason = against_reference.reason;
    } else if (s.jitter_off_edge > 0) {
        s.verdict = StressVerdict::fragile;
        s.reason = fmt::format("a one-ULP light move changed {} pixels off any edge", s.jitter_off_edge);
    } else {
        s.verdict = StressVerdict::robust;
    }
}

}  // namespace

const char* to_string(StressVerdict verdict) {
    switch (verdict) {
        case StressVerdict::robust: return "robust";
        case StressVerdict::fragile: return "fragile";
        case StressVerdict::broken: return "broken";
        case StressVerdict::skipped: return "skipped";
    }
    return "?";
}

StressScore score_stress_image(const Image& image, const Image& jittered, const ReferenceImage& reference,
                               const Tolerance& tolerance) {
    StressScore s;
    const ImageGates gates = gate_image(image, true);
    for (int c = 0; c < 3; ++c) s.nan += gates.nan_count[static_cast<std::size_t>(c)], s.inf += gates.inf_count[static_cast<std::size_t>(c)];

    const ScaledImages scaled = scale(image, jittered, reference);
    const ReferenceError error = reference_error(scaled.image, scaled.reference_values);
    s.max_error = error.max_abs;
    s.p99_error = error.p99_abs;
    s.max_x = error.max_x;
    s.max_y = error.max_y;

    const PairVerdict against_reference = check_identical(scaled.image, scaled.reference, tolerance);
    s.hard_pixels = against_reference.hard_pixels;
    s.edge_pixels = against_reference.edge_pixels;
    // Every pixel the move changed by more than the tolerance must sit on an edge.
    const PairVerdict jitter = check_identical(scaled.image, scaled.jittered,
                                               {.max_abs = tolerance.max_abs,
                                                .mean_abs = std::numeric_limits<double>::infinity(),
                                                .edge_fraction = 1});
    s.jitter_changed = jitter.diff.pixels_over;
    s.jitter_off_edge = jitter.hard_pixels;
    judge(s, against_reference, tolerance);
    return s;
}

}  // namespace litbench
