// PNGs carry the sRGB codes of the linear values (by the table, the same as
// rounding the formula), EXRs the floats unchanged; and the parallel writer
// runs every task once and passes a failure on.
#include <atomic>
#include <cmath>
#include <stdexcept>
#include <vector>

#include <fmt/core.h>
#include <gtest/gtest.h>

#include "core/parallel.hpp"
#include "image/image.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;
using namespace litbench;

namespace {

// Every 8-bit code's neighbourhood, both ends, NaN and values out of range.
Image ramp() {
    std::vector<float> values = {NAN, -1.0f, 0.0f, 1e-9f, 0.0031308f, 0.5f, 1.0f, 2.0f, INFINITY};
    for (int k = 0; k < 256; ++k)
        for (const float offset : {-1e-4f, 0.0f, 1e-4f}) values.push_back(srgb_decode((static_cast<float>(k) + 0.5f) / 255.0f + offset));
    Image image{.width = static_cast<int>(values.size()), .height = 1, .channels = 4};
    for (const float v : values) image.pixels.insert(image.pixels.end(), {v, v, v, 1.0f});  // OIIO would premultiply a PNG's alpha on read
    return image;
}

float expected_code(float linear) {
    if (!(linear > 0)) return 0;
    return std::round(srgb_encode(linear) * 255.0f);
}

}  // namespace

TEST(ImageFiles, PngHoldsTheRoundedSrgbCodeOfEveryValue) {
    const Image image = ramp();
    const auto file = lt::temporary_folder("png-codes") / "ramp.png";
    write_image(file, image);
    const Image read = read_image(file);
    ASSERT_EQ(read.width, image.width);
    for (int x = 0; x < image.width; ++x) {
        SCOPED_TRACE(fmt::format("linear value {}", image.at(x, 0, 0)));
        // A value within float rounding of a code boundary may land on either side.
        EXPECT_LE(std::abs(std::round(read.at(x, 0, 0) * 255.0f) - expected_code(image.at(x, 0, 0))), 1.0f);
        EXPECT_EQ(read.at(x, 0, 3), 1.0f);
    }
    int exact = 0;
    for (int x = 0; x < image.width; ++x) exact += std::round(read.at(x, 0, 0) * 255.0f) == expected_code(image.at(x, 0, 0));
    EXPECT_GE(exact, image.width - 256);  // at most the values placed on boundaries differ
}

TEST(ImageFiles, ExrKeepsTheFloats) {
    Image image = ramp();
    for (float& v : image.pixels)
        if (!std::isfinite(v)) v = 0;
    const auto file = lt::temporary_folder("exr-floats") / "ramp.exr";
    write_image(file, image);
    EXPECT_EQ(read_image(file).pixels, image.pixels);
}

TEST(Parallel, RunsEveryTaskOnceAndRethrowsAFailure) {
    std::vector<std::atomic<int>> calls(100);
    run_in_parallel(calls.size(), [&](std::size_t i) { ++calls[i]; });
    for (const auto& c : calls) EXPECT_EQ(c, 1);
    std::atomic<int> ran = 0;
    EXPECT_THROW(run_in_parallel(10,
                                 [&](std::size_t i) {
                                     ++ran;
                                     if (i == 3) throw std::runtime_error("task 3");
                                 }),
                 std::runtime_error);
    EXPECT_EQ(ran, 10);  // the others still ran: no half-written set of files
}
