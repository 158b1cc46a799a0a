#include <fstream>

#include <gtest/gtest.h>

#include "compare/image_diff.hpp"
#include "draw/render_case.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

Image draw_with(ProgramCache& cache, const PreparedCase& prepared) {
    const CaseRenderer renderer(lt::context(), prepared, &cache);
    renderer.draw_frame();
    return renderer.read();
}

}  // namespace

TEST(ProgramCache, SecondRunLoadsTheBinaryAndDrawsTheSamePicture) {
    const auto folder = lt::temporary_folder("programs");
    const std::string driver = lt::context().info().renderer + "|" + lt::context().info().version;
    const PreparedCase prepared = prepare_case(lt::catalogue(), lt::data(), lt::context().info().limits,
                                               {.scene = "spot", .variant = "spot/acos", .width = 96, .height = 72});
    ProgramCache first(folder, driver);
    const Image compiled = draw_with(first, prepared);
    draw_with(first, prepared);
    EXPECT_EQ(first.compiled(), 1u);
    EXPECT_EQ(first.reused(), 1u) << "the same sources in one run are compiled once";

    ProgramCache second(folder, driver);
    const Image loaded = draw_with(second, prepared);
    EXPECT_EQ(second.compiled(), 0u);
    EXPECT_EQ(second.loaded(), 1u);
    EXPECT_EQ(diff_images(compiled, loaded, 0).max_abs, 0.0);

    ProgramCache other_driver(folder, driver + " (another build)");
    draw_with(other_driver, prepared);
    EXPECT_EQ(other_driver.compiled(), 1u) << "a binary is keyed by the driver string";
}

TEST(ProgramCache, FormatsAreCheckedAgainstWhatTheDriverOffers) {
    EXPECT_TRUE(binary_format_offered(0x8741, {0x8740, 0x8741}));
    EXPECT_FALSE(binary_format_offered(0x8741, {0x8740})) << "a driver update can drop a format under the same strings";
    EXPECT_FALSE(binary_format_offered(0x8741, {})) << "a driver that offers none takes no binary";
}

TEST(ProgramCache, ABinaryInAFormatNoLongerOfferedIsCompiledSilently) {
    const auto folder = lt::temporary_folder("programs-format");
    const std::string driver = lt::context().info().renderer + "|" + lt::context().info().version;
    const PreparedCase prepared = prepare_case(lt::catalogue(), lt::data(), lt::context().info().limits,
                                               {.scene = "spot", .variant = "spot/cos", .width = 32, .height = 24});
    ProgramCache first(folder, driver);
    const Image compiled = draw_with(first, prepared);
    // Rewrite each stored binary's format (its first four bytes) to one no driver offers.
    std::size_t rewritten = 0;
    for (const auto& entry : std::filesystem::directory_iterator(folder)) {
        std::fstream file(entry.path(), std::ios::in | std::ios::out | std::ios::binary);
        const GLenum unknown = 0x7fff0001;
        file.write(reinterpret_cast<const char*>(&unknown), sizeof unknown);
        ++rewritten;
    }
    if (rewritten == 0) GTEST_SKIP() << "this driver stores no program binaries: " << lt::context().info().renderer;
    ASSERT_FALSE(binary_format_offered(0x7fff0001, offered_binary_formats()));
    ProgramCache second(folder, driver);
    const Image again = draw_with(second, prepared);  // a GL error here would be a DeviceError
    EXPECT_EQ(second.loaded(), 0u);
    EXPECT_EQ(second.compiled(), 1u);
    EXPECT_EQ(diff_images(compiled, again, 0).max_abs, 0.0);
}
