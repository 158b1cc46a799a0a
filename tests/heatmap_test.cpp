// Heatmaps on the one logarithmic scale they all share (compare/heatmap.hpp),
// read back from the PNG files litbench writes, through OpenImageIO.
#include <array>
#include <cmath>
#include <filesystem>
#include <utility>
#include <string>

#include <OpenImageIO/imagebuf.h>
#include <gtest/gtest.h>

#include "compare/heatmap.hpp"
#include "image/image.hpp"
#include "test_support.hpp"

namespace lt = litbench::testing;
namespace OIIO = OIIO_NAMESPACE;
using litbench::Image;

namespace {

Image grey(int width, int height, float value) {
    Image image{.width = width, .height = height};
    image.pixels.assign(static_cast<std::size_t>(width * height * 4), value);
    return image;
}

Image with_difference(Image image, int x, int y, float by) {
    image.at(x, y, 1) += by;
    return image;
}

struct Png {
    OIIO::ImageBuf pixels;
    std::array<int, 3> at(int x, int y) const {
        std::array<float, 3> c{};
        pixels.getpixel(x, y, c.data(), 3);
        return {static_cast<int>(std::lround(c[0] * 255)), static_cast<int>(std::lround(c[1] * 255)), static_cast<int>(std::lround(c[2] * 255))};
    }
    std::string metadata(const std::string& key) const { return pixels.spec().get_string_attribute(key); }
};

Png read_png(const std::filesystem::path& file) {
    Png png{OIIO::ImageBuf(file.string())};
    png.pixels.read(0, 0, true, OIIO::TypeDesc::FLOAT);
    return png;
}

Png heatmap_file(const std::string& name, const Image& a, const Image& b) {
    const auto file = lt::temporary_folder("heatmap") / (name + ".png");
    litbench::write_heatmap(file, litbench::difference_heatmap(a, b));
    return read_png(file);
}

// `litbench diff A B -o heat.png` on two EXR files: its output and its heatmap.
std::pair<std::string, Png> diff_heatmap(const std::string& name, const Image& a, const Image& b) {
    const auto folder = lt::temporary_folder("heatmap-diff-" + name);
    litbench::write_image(folder / "a.exr", a);
    litbench::write_image(folder / "b.exr", b);
    const auto result = lt::run_litbench("diff " + (folder / "a.exr").string() + " " + (folder / "b.exr").string() + " -o " +
                                         (folder / "heat.png").string());
    EXPECT_EQ(result.exit_code, 0) << result.output;
    return {result.output, read_png(folder / "heat.png")};
}

}  // namespace

TEST(Heatmap, TheLevelIsLogarithmicBetweenTheFloorAndTheTop) {
    EXPECT_EQ(litbench::heatmap_level(0), 0);
    EXPECT_EQ(litbench::heatmap_level(litbench::heatmap_floor), 0);
    EXPECT_EQ(litbench::heatmap_level(litbench::heatmap_top), 1);
    EXPECT_EQ(litbench::heatmap_level(5), 1);
    EXPECT_EQ(litbench::heatmap_level(INFINITY), 1);
    EXPECT_EQ(litbench::heatmap_level(NAN), 1);
    const double one_decade = litbench::heatmap_level(litbench::heatmap_floor * 10);
    EXPECT_GT(one_decade, 0);
    EXPECT_NEAR(litbench::heatmap_level(litbench::heatmap_floor * 100), 2 * one_decade, 1e-12) << "decades evenly spaced";
}

TEST(Heatmap, OneDifferenceHasOneColourWhateverElseTheImageHolds) {
    const Image a = grey(40, 30, 0.5f);
    const Image small_only = with_difference(a, 5, 5, 1e-3f);
    const Image small_and_large = with_difference(small_only, 30, 20, 0.5f);
    const Png first = heatmap_file("small", a, small_only);
    const Png second = heatmap_file("small-and-large", a, small_and_large);
    EXPECT_EQ(first.at(5, 5), second.at(5, 5)) << "the same difference, the same colour: the scale is shared, not per image";
    EXPECT_NE(second.at(5, 5), second.at(30, 20)) << "a larger difference is another colour";
    EXPECT_EQ(first.at(38, 2), (std::array<int, 3>{0, 0, 0})) << "no difference is black";
}

TEST(Heatmap, DecadesBelowTheLargestDifferenceStayVisible) {
    const Image a = grey(40, 30, 0.5f);
    const Image b = with_difference(with_difference(with_difference(a, 2, 2, 1e-5f), 10, 10, 1e-4f), 20, 20, 0.5f);
    const Png png = heatmap_file("decades", a, b);
    EXPECT_NE(png.at(2, 2), (std::array<int, 3>{0, 0, 0})) << "1e-5 is 50,000 times below the worst, and still not black";
    EXPECT_NE(png.at(2, 2), png.at(10, 10)) << "a decade apart, another colour";
}

TEST(Heatmap, TheWorstPixelIsBoxedInCyanAndNamedInTheMetadata) {
    const Image a = grey(40, 30, 0.5f);
    const Png png = heatmap_file("worst", a, with_difference(with_difference(a, 20, 15, 0.25f), 3, 3, 1e-3f));
    EXPECT_EQ(png.at(15, 15), (std::array<int, 3>{0, 255, 255})) << "five pixels left of the worst: the box";
    EXPECT_EQ(png.at(20, 10), (std::array<int, 3>{0, 255, 255})) << "five pixels above it";
    EXPECT_EQ(png.metadata("litbench:worst_pixel"), "20,15");
    EXPECT_EQ(png.metadata("litbench:worst"), "0.25");
    EXPECT_NE(png.metadata("litbench:scale").find("log10"), std::string::npos);
}

TEST(Heatmap, NothingIsBoxedWhenNoPixelIsOverTheFloor) {
    const Image a = grey(20, 20, 0.5f);
    const Png png = heatmap_file("same", a, a);
    for (int y = 0; y < 20; ++y)
        for (int x = 0; x < 20; ++x) ASSERT_EQ(png.at(x, y), (std::array<int, 3>{0, 0, 0})) << x << "," << y;
}

TEST(Heatmap, TheColourBarRunsFromFullColourAtTheTopToBlackAtTheBottom) {
    const Image a = grey(40, 100, 0.5f);
    const Image b = with_difference(a, 1, 1, 2.0f);  // over the top: full colour
    const Png png = heatmap_file("bar", a, b);
    const int width = png.pixels.spec().width;
    ASSERT_GT(width, 40) << "the bar sits to the right of the heatmap";
    int bar_x = -1;  // the first column right of the heatmap that is coloured at the top
    for (int x = 40; x < width && bar_x < 0; ++x)
        if (png.at(x, 0) != (std::array<int, 3>{0, 0, 0})) bar_x = x;
    ASSERT_GE(bar_x, 0) << "no bar";
    EXPECT_EQ(png.at(bar_x + 1, 0), png.at(1, 1)) << "the bar's top is the colour of a difference over the top";
    EXPECT_EQ(png.at(bar_x + 1, 99), (std::array<int, 3>{0, 0, 0})) << "its bottom is black";
}

// diff writes its heatmap through the same writer as check, stress and run
// --images (compare/evidence.cpp): one scale, its bar, the worst pixel boxed.
TEST(Heatmap, DiffsHeatmapHasTheSharedScaleItsColourBarAndItsWorstPixelBoxed) {
    const Image a = grey(40, 30, 0.5f);
    const Image b = with_difference(with_difference(a, 20, 15, 0.25f), 3, 3, 1e-3f);
    const auto [output, png] = diff_heatmap("worst", a, b);
    const Png direct = heatmap_file("direct", a, with_difference(a, 3, 3, 1e-3f));
    EXPECT_EQ(png.at(3, 3), direct.at(3, 3)) << "a 1e-3 difference has the colour it has in any other heatmap";
    EXPECT_GT(png.pixels.spec().width, 40) << "the colour bar to the right";
    EXPECT_EQ(png.at(15, 15), (std::array<int, 3>{0, 255, 255})) << "the box round the worst pixel";
    EXPECT_EQ(png.metadata("litbench:worst_pixel"), "20,15");
    EXPECT_NE(output.find("worst 0.25 at (20, 15), boxed"), std::string::npos) << output;
}

TEST(Heatmap, DiffSaysNothingIsBoxedWhereNoPixelIsOverTheFloor) {
    const Image a = grey(20, 20, 0.5f);
    const auto [output, png] = diff_heatmap("same", a, a);
    EXPECT_EQ(output.find("), boxed"), std::string::npos) << "no box was drawn: " << output;
    EXPECT_NE(output.find("none boxed"), std::string::npos) << output;
    EXPECT_EQ(png.at(0, 0), (std::array<int, 3>{0, 0, 0}));
}
