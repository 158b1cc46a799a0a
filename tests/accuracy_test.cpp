#include <cmath>
#include <fstream>
#include <regex>

#include <OpenImageIO/imagebufalgo.h>
#include <glm/glm.hpp>
#include <gtest/gtest.h>

#include "compare/image_diff.hpp"
#include "compare/image_gates.hpp"
#include "draw/render_case.hpp"
#include "reference/reference_cache.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;
namespace OIIO = OIIO_NAMESPACE;

namespace {

Image render(const std::string& variant, const std::string& scene, int w = 400, int h = 300) {
    return render_case(lt::context(), lt::catalogue(), lt::data(), {.scene = scene, .variant = variant, .width = w, .height = h});
}

ReferenceError error_against_reference(const std::string& variant, const std::string& scene) {
    const PreparedCase p = prepare_case(lt::catalogue(), lt::data(), lt::context().info().limits,
                                        {.scene = scene, .variant = variant, .width = 400, .height = 300});
    ReferenceCache cache(lt::context(), lt::data());
    const CaseRenderer renderer(lt::context(), p);
    renderer.draw_frame();
    return reference_error(renderer.read(), cache.reference(p));
}

// One directional light straight from the camera onto a unit sphere at the origin.
Scene sphere_scene(int size) {
    SceneSpec spec;
    spec.name = "analytic-sphere";
    spec.camera = {.eye = {0, 0, 3}, .center = {0, 0, 0}, .up = {0, 1, 0}, .fovy_deg = 60, .near = 0.3f, .far = 100};
    spec.meshes.push_back({.shape = {.kind = ShapeKind::sphere, .params = {{"radius", 1}, {"slices", 256}, {"stacks", 128}}},
                           .material = {.ka = glm::vec3(0), .kd = glm::vec3(1), .ks = glm::vec3(0), .shininess = 1}});
    LightSpec light;
    light.kind = LightKind::directional;
    light.position = {0.3f, 0.4f, 1};
    light.ld = light.ls = glm::vec3(1);
    spec.lights.push_back(light);
    return build_scene(spec, {.width = size, .height = size});
}

// Ray-sphere hit through each pixel centre, in double: the G-buffer an exact rasteriser would give.
GBuffer analytic_gbuffer(const Scene& scene) {
    const int n = scene.options.width;
    GBuffer g{n, n, std::vector<float>(static_cast<std::size_t>(n) * n * 4, 0), std::vector<float>(static_cast<std::size_t>(n) * n * 4, 0)};
    const double tan_half = std::tan(glm::radians(30.0));
    for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
            const std::size_t i = (static_cast<std::size_t>(y) * n + x) * 4;
            const glm::dvec3 dir = glm::normalize(glm::dvec3(((x + 0.5) / n * 2 - 1) * tan_half, (1 - (y + 0.5) / n * 2) * tan_half, -1));
            const glm::dvec3 centre(0, 0, -3);  // the sphere in eye space
            const double b = glm::dot(dir, centre), c = glm::dot(centre, centre) - 1, disc = b * b - c;
            g.position[i + 3] = -1;
            if (disc < 0) continue;
            const glm::dvec3 p = dir * (b - std::sqrt(disc));
            const glm::dvec3 normal = p - centre;
            for (int k = 0; k < 3; ++k) g.position[i + k] = static_cast<float>(p[k]), g.normal[i + k] = static_cast<float>(normal[k]);
            g.position[i + 3] = 0;
        }
    return g;
}

}  // namespace

TEST(Accuracy, ReferenceMatchesTheAnalyticLambertSphere) {
    const Scene scene = sphere_scene(64);
    const GBuffer g = analytic_gbuffer(scene);
    const ReferenceImage ref = reference_image(g, scene, ReferenceModel{});
    const glm::dvec3 s = glm::normalize(glm::dvec3(scene.lights[0].position));
    int checked = 0;
    for (std::size_t i = 0; i < static_cast<std::size_t>(64 * 64); ++i) {
        if (!g.covered(i)) continue;
        const glm::dvec3 n = glm::normalize(glm::dvec3(g.normal[i * 4], g.normal[i * 4 + 1], g.normal[i * 4 + 2]));
        const double lambert = std::max(glm::dot(n, s), 0.0);
        for (int k = 0; k < 3; ++k) ASSERT_NEAR(ref.rgb[i * 3 + static_cast<std::size_t>(k)], lambert, 1e-6) << i;
        ++checked;
    }
    EXPECT_GT(checked, 64 * 64 / 4);
}

TEST(Accuracy, GpuGbufferOfTheSphereIsCloseToAnalytic) {
    const Scene scene = sphere_scene(64);
    const GBuffer gpu = render_gbuffer(lt::context(), scene, lt::data());
    const GBuffer exact = analytic_gbuffer(scene);
    const ReferenceImage a = reference_image(gpu, scene, ReferenceModel{});
    const ReferenceImage b = reference_image(exact, scene, ReferenceModel{});
    // Interior pixels only: silhouette pixels may be covered in one and not the other.
    double worst = 0;
    for (int y = 16; y < 48; ++y)
        for (int x = 16; x < 48; ++x)
            for (int k = 0; k < 3; ++k) {
                const std::size_t i = (static_cast<std::size_t>(y) * 64 + x) * 3 + static_cast<std::size_t>(k);
                worst = std::max(worst, std::abs(a.rgb[i] - b.rgb[i]));
            }
    EXPECT_LT(worst, 2e-3) << "a 256x128 sphere's normals are within its tessellation error";
}

TEST(Accuracy, PlantedNanFailsTheGate) {
    Image image = render("specular/blinn", "perfragment", 64, 48);
    ASSERT_TRUE(gate_image(image, false).pass);
    image.at(10, 20, 1) = std::nanf("");
    const ImageGates gates = gate_image(image, false);
    EXPECT_FALSE(gates.pass);
    EXPECT_EQ(gates.nan_count[1], 1u);
    EXPECT_NE(gates.reason.find("1 NaN"), std::string::npos) << gates.reason;
}

TEST(Accuracy, PlantedDifferenceFailsIdentical) {
    const Image a = render("specular/blinn", "perfragment", 64, 48);
    Image b = a;
    ASSERT_TRUE(check_identical(a, b, {}).pass);
    b.at(33, 7, 0) += 1e-3f;
    const PairVerdict v = check_identical(a, b, {});
    EXPECT_FALSE(v.pass);
    EXPECT_EQ(v.diff.max_x, 33);
    EXPECT_EQ(v.diff.max_y, 7);
    EXPECT_NEAR(v.diff.max_abs, 1e-3, 1e-6);
    EXPECT_NE(v.reason.find("33,7"), std::string::npos) << v.reason;
    Image c = a;
    c.at(5, 5, 2) = std::nanf("");
    EXPECT_FALSE(check_identical(a, c, {}).pass) << "a NaN must never compare equal";
}

// docs/shading.md, Image comparison: OIIO 2.4's compare() forces a NaN pixel's error to 0.
// If OIIO changes this, the pin tells us; litbench never relies on it.
TEST(Accuracy, OiioCompareDoesNotCountNanPixels) {
    OIIO::ImageBuf a(OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::FLOAT)), b(OIIO::ImageSpec(4, 4, 3, OIIO::TypeDesc::FLOAT));
    OIIO::ImageBufAlgo::zero(a);
    OIIO::ImageBufAlgo::zero(b);
    const float nan_pixel[3] = {std::nanf(""), std::nanf(""), std::nanf("")};
    b.setpixel(1, 1, nan_pixel, 3);
    const auto result = OIIO::ImageBufAlgo::compare(a, b, 1e-4f, 1e-4f);
    EXPECT_EQ(result.nfail, 0u) << "OIIO now counts NaN pixels: the pin can be relaxed";
    Image ours{4, 4, 3, std::vector<float>(48, 0.0f)};
    Image theirs = ours;
    theirs.at(1, 1, 0) = std::nanf("");
    EXPECT_FALSE(gate_image(theirs, true).pass);
}

TEST(Accuracy, GouraudErrsMoreThanPerFragmentOnTheCoarseTorus) {
    const ReferenceError gouraud = error_against_reference("interpolation/gouraud", "gouraud");
    const ReferenceError fragment = error_against_reference("interpolation/perfragment", "gouraud");
    EXPECT_GT(gouraud.max_abs, 10 * fragment.max_abs);
    EXPECT_GT(gouraud.mean_abs, 10 * fragment.mean_abs);
    EXPECT_LT(fragment.max_abs, 1e-4) << "per-fragment shading is the reference up to float rounding";
}

TEST(Accuracy, CheckPassesOnTheWholeCatalogue) {
    const auto result = lt::run_litbench("check --size 320x240");
    EXPECT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("check passed"), std::string::npos) << result.output;
    EXPECT_NE(result.output.find("spot/acos"), std::string::npos);
}

TEST(Accuracy, CheckImagesWritesPngExrAndHeatmaps) {
    const auto folder = lt::temporary_folder("check-images");
    const auto result = lt::run_litbench("check --size 96x72 --filter '^spot/' --images " + folder.string());
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_TRUE(std::filesystem::exists(folder / "spot_acos@spot.png"));
    EXPECT_TRUE(std::filesystem::exists(folder / "spot_acos@spot.exr"));
    int heatmaps = 0;
    for (const auto& e : std::filesystem::directory_iterator(folder))
        heatmaps += e.path().string().find("--vs--") != std::string::npos && e.path().extension() == ".png";
    EXPECT_GE(heatmaps, 2);
}

TEST(Accuracy, DiffOfTwoFilesMatchesIdiff) {
    const auto folder = lt::temporary_folder("diff");
    write_image(folder / "a.exr", render("specular/blinn", "perfragment", 160, 120));
    write_image(folder / "b.exr", render("specular/phong", "perfragment", 160, 120));
    const auto ours = lt::run_litbench("diff " + (folder / "a.exr").string() + " " + (folder / "b.exr").string() + " -o " +
                                       (folder / "heat.png").string());
    ASSERT_EQ(ours.exit_code, 0) << ours.output;
    std::smatch m;
    ASSERT_TRUE(std::regex_search(ours.output, m, std::regex("max abs error\\s+([0-9.e+-]+) @ \\((\\d+), (\\d+)")));
    const double our_max = std::stod(m[1]);
    EXPECT_TRUE(std::filesystem::exists(folder / "heat.png"));

    const std::string idiff = lt::run_shell("idiff -a " + (folder / "a.exr").string() + " " + (folder / "b.exr").string()).output;
    ASSERT_TRUE(std::regex_search(idiff, m, std::regex("Max error\\s*=\\s*([0-9.e+-]+) @ \\((\\d+), (\\d+)"))) << idiff;
    EXPECT_NEAR(our_max, std::stod(m[1]), 1e-5 * std::max(1.0, our_max)) << idiff;
}
