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
