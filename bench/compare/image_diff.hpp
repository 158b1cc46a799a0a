#pragma once
// Pixelwise comparison of two float images over their colour channels (RGB;
// alpha is constant 1 in every variant and would dilute the means).
#include <cstddef>

#include "image/image.hpp"
#include "spec/variant_spec.hpp"

namespace litbench {

struct PixelDiff {
    double max_abs = 0;
    int max_x = -1, max_y = -1, max_channel = -1;  // where max_abs is
    double mean_abs = 0;
    double rms = 0;
    double psnr_db = 0;  // against a peak of 1.0; infinite when identical
    std::size_t pixels = 0;
    std::size_t pixels_over = 0;  // any channel above the threshold
};

// InputError when sizes or channel counts differ.
PixelDiff diff_images(const Image& a, const Image& b, double threshold);

struct PairVerdict {
    bool pass = false;
    PixelDiff diff;
    std::size_t edge_pixels = 0;  // over max_abs but matched by a 3x3 neighbour
    std::size_t hard_pixels = 0;  // over max_abs and not on an edge
    double hard_max_abs = 0;      // the largest error among them (infinite for NaN)
    std::string reason;           // why it failed, naming the pixel
};

// Relation `identical`: max abs and mean within the tolerance, with pixels on
// discontinuities (a toon band or cone edge that moved by an ulp) accepted
// when each image's value lies within the range the other spans over the 3x3
// neighbourhood, up to tolerance.edge_fraction of all pixels.
PairVerdict check_identical(const Image& a, const Image& b, const Tolerance& tolerance);

// Relation `must_differ`: somewhere the images differ by more than 2/255, so
// two names never silently run the same shader.
PairVerdict check_must_differ(const Image& a, const Image& b);

constexpr double must_differ_threshold = 2.0 / 255.0;

}  // namespace litbench
