#include <fstream>
#include <fmt/core.h>
#include <limits>
#include <set>
#include <sstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "results/stress_results.hpp"
#include "scene/scene.hpp"
#include "stress/stress_suite.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

const std::vector<StressCase>& cases() {
    static const std::vector<StressCase> all = load_stress_cases(lt::data(), lt::catalogue());
    return all;
}

const StressCase& stress_case(const std::string& name) {
    for (const StressCase& c : cases())
        if (c.name == name) return c;
    throw std::runtime_error("no stress case " + name);
}

StressReport run(const std::string& variants, const std::string& case_names) {
    return run_stress(lt::context(), lt::catalogue(), lt::data(), cases(),
                      {.filter = "^(" + variants + ")$", .case_filter = "^(" + case_names + ")$"});
}

const StressScore& score(const StressReport& report, const std::string& variant, const std::string& case_name) {
    for (const StressScore& s : report.scores)
        if (s.variant == variant && s.stress_case == case_name) return s;
    throw std::runtime_error(variant + " did not run on " + case_name);
}

bool caught(const StressScore& s) { return s.verdict == StressVerdict::fragile || s.verdict == StressVerdict::broken; }

Image flat_image(int w, int h, float value) {
    Image image{w, h, 4, std::vector<float>(static_cast<std::size_t>(w) * h * 4, value)};
    for (std::size_t i = 3; i < image.pixels.size(); i += 4) image.pixels[i] = 1;
    return image;
}

ReferenceImage flat_reference(int w, int h, double value) {
    return {w, h, std::vector<double>(static_cast<std::size_t>(w) * h * 3, value)};
}

StressScore score_flat(const Image& image, const Image& jittered) {
    return score_stress_image(image, jittered, flat_reference(image.width, image.height, 0.5), Tolerance{.edge_fraction = 0.001});
}

std::filesystem::path write_case(const std::filesystem::path& dir, const std::string& text) {
    const auto file = dir / "case.toml";
    std::ofstream(file) << text;
    return file;
}

}  // namespace

// The scoring itself: each verdict is reachable, so a suite that found
// nothing could not pass for one that looked.
TEST(StressScore, JudgesNanWrongPixelsSmallErrorsAndFlicker) {
    const Image good = flat_image(32, 32, 0.5f);
    EXPECT_EQ(score_flat(good, good).verdict, StressVerdict::robust);

    Image nan = good;
    nan.at(5, 5, 1) = std::numeric_limits<float>::quiet_NaN();
    const StressScore with_nan = score_flat(nan, nan);
    EXPECT_EQ(with_nan.verdict, StressVerdict::broken);
    EXPECT_EQ(with_nan.nan, 1u);

    Image dark = good;
    for (int c = 0; c < 3; ++c) dark.at(16, 16, c) = 0.0f;  // a dark centre pixel
    const StressScore with_dark = score_flat(dark, dark);
    EXPECT_EQ(with_dark.verdict, StressVerdict::broken);
    EXPECT_EQ(with_dark.hard_pixels, 1u);
    EXPECT_EQ(with_dark.max_x, 16);
    EXPECT_EQ(with_dark.max_y, 16);

    const StressScore slightly_off = score_flat(flat_image(32, 32, 0.501f), flat_image(32, 32, 0.501f));
    EXPECT_EQ(slightly_off.verdict, StressVerdict::fragile);

    Image flipped = good;
    flipped.at(7, 7, 0) = 0.5f + 1e-3f;  // a one-ULP move that changed a pixel off any edge
    const StressScore flicker = score_flat(good, flipped);
    EXPECT_EQ(flicker.jitter_changed, 1u);
    EXPECT_EQ(flicker.jitter_off_edge, 1u);
    EXPECT_EQ(flicker.verdict, StressVerdict::fragile);
}

TEST(StressScore, JudgesHugeValuesRelativeToTheReference) {
    const Image image = flat_image(8, 8, 1e38f);
    // Off by 1e31 in absolute terms, by 1e-7 relative to the value.
    const ReferenceImage reference = flat_reference(8, 8, double(1e38f) * (1 + 1e-7));
    const StressScore s = score_stress_image(image, image, reference, Tolerance{});
    EXPECT_LT(s.max_error, 2e-7);
    EXPECT_EQ(s.verdict, StressVerdict::robust);
}

TEST(StressCases, OverridesMergeIntoTheBaseScene) {
    const StressCase& c = stress_case("spot-on-axis");
    const SceneSpec base = lt::catalogue().scene("spot");
    ASSERT_EQ(c.scene.lights.size(), 1u);
    EXPECT_EQ(c.scene.lights[0].position, glm::vec3(3, 10, 0));
    EXPECT_EQ(c.scene.lights[0].spot_cutoff_deg, base.lights[0].spot_cutoff_deg);  // kept from the base
    EXPECT_EQ(c.scene.meshes.size(), base.meshes.size());
    EXPECT_EQ(c.scene.camera.eye, glm::vec3(3, 20, 0));
    EXPECT_EQ(c.scene.camera.fovy_deg, base.camera.fovy_deg);
    EXPECT_NE(c.scene.file, base.file);  // its own identity for reference caches

    const StressCase& replaced = stress_case("toon-facing-light");
    ASSERT_EQ(replaced.scene.lights.size(), 1u);
    EXPECT_EQ(replaced.scene.lights[0].kind, LightKind::directional);
}

TEST(StressCases, BadFilesNameTheFileLineAndKey) {
    const auto dir = lt::temporary_folder("stress-bad");
    const auto expect_error = [&](const std::string& text, const std::string& needle) {
        const auto file = write_case(dir, text);
        try {
            (void)load_stress_case(file, lt::catalogue());
            ADD_FAILURE() << "accepted: " << text;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
        }
    };
    const std::string head = "description = \"x\"\nscene = \"spot\"\n";
    expect_error(head + "[[overrides.light]]\ncutof_deg = 3\n", (dir / "case.toml").string() + ":4: unknown key 'light[0].cutof_deg'");
    expect_error(head + "[[overrides.light]]\ncutoff_deg = 120\n", (dir / "case.toml").string() + ":4: key 'light[0].cutoff_deg'");
    expect_error(head + "catches = [\"spot/nope\"]\n", ":3: key 'catches'");
    expect_error(head + "size = \"12\"\n", ":3: key 'size'");
    expect_error(head + "light_count = \"max\"\nmax_light_count = 4\n", "key 'light_count': needs a scene with a [light_ring]");
    expect_error(head + "colour = 1\n", "key 'colour'");
    expect_error("description = \"x\"\nscene = \"nowhere\"\n", ":2: key 'scene': unknown scene 'nowhere'");
    expect_error(head + "catches = [\"fog/linear-z\"]\n", ":3: key 'catches': scene 'spot+case' has a spot light");
    expect_error(head + "[params]\ntoon_level = 1\n", ":4: key 'params.toon_level': no variant declares this parameter");
    expect_error(head + "[overrides]\norigin = [0, nan, 0]\n", "key 'origin'");
}

TEST(StressCases, OverridesAppendAndReplaceReplacesWholeKeys) {
    const auto dir = lt::temporary_folder("stress-merge");
    const std::string head = "description = \"x\"\nscene = \"spot\"\n";
    const StressCase appended = load_stress_case(
        write_case(dir, head + "[[overrides.light]]\nexponent = 7\n[[overrides.light]]\nkind = \"point\"\nposition = [1, 2, 3]\n"),
        lt::catalogue());
    ASSERT_EQ(appended.scene.lights.size(), 2u);
    EXPECT_EQ(appended.scene.lights[0].spot_exponent, 7);
    EXPECT_EQ(appended.scene.lights[0].kind, LightKind::spot);  // merged: the base's keys stay
    EXPECT_EQ(appended.scene.lights[1].position, glm::vec3(1, 2, 3));

    const StressCase emptied = load_stress_case(write_case(dir, head + "[replace]\nlight = []\n"), lt::catalogue());
    EXPECT_TRUE(emptied.scene.lights.empty());

    // [replace] drops the base's keys: a camera with only an eye gets the defaults for the rest.
    const StressCase replaced = load_stress_case(write_case(dir, head + "[replace]\ncamera = { eye = [0, 0, 9] }\n"), lt::catalogue());
    EXPECT_EQ(replaced.scene.camera.eye, glm::vec3(0, 0, 9));
    EXPECT_EQ(replaced.scene.camera.center, CameraSpec{}.center);
    EXPECT_NE(lt::catalogue().scene("spot").camera.center, CameraSpec{}.center);
}

TEST(StressScene, CameraRelativeMatricesDoNotDependOnTheOrigin) {
    SceneSpec far = lt::catalogue().scene("perfragment");
    const Scene near_scene = build_scene(far, {.width = 64, .height = 48});
    far.origin = glm::dvec3(1e6);
    const Scene far_scene = build_scene(far, {.width = 64, .height = 48});
    for (std::size_t m = 0; m < near_scene.meshes.size(); ++m)
        for (int i = 0; i < 4; ++i)
            for (int j = 0; j < 4; ++j)
                EXPECT_NEAR(far_scene.meshes[m].model_view[i][j], near_scene.meshes[m].model_view[i][j], 1e-6);
    EXPECT_NEAR(glm::distance(glm::vec3(far_scene.lights[0].position), glm::vec3(near_scene.lights[0].position)), 0, 1e-6);
    EXPECT_EQ(far_scene.camera_world, glm::vec3(glm::dvec3(far.camera.eye) + far.origin));
}

// Each guarded form stays robust (no NaN or Inf, within the case's
// tolerance, no flicker off band edges) on every case it runs on.
TEST(StressSuite, GuardedVariantsAreRobustOnEveryCase) {
    LITBENCH_EXPECTS_DRIVER("llvmpipe", "pow precision (GLSL allows about 3e-4 relative error at exponent 1000; the guarded forms hold 1e-4 here)");
    std::string guarded;
    for (const VariantSpec& v : lt::catalogue().variants())
        if (v.stress_robust) guarded += (guarded.empty() ? "" : "|") + v.id;
    ASSERT_FALSE(guarded.empty());
    const StressReport report = run(guarded, ".*");
    std::set<std::string> seen;
    for (const StressScore& s : report.scores) {
        seen.insert(s.variant);
        EXPECT_EQ(s.nan + s.inf, 0u) << s.variant << " on " << s.stress_case;
        EXPECT_EQ(s.verdict, StressVerdict::robust) << s.variant << " on " << s.stress_case << ": " << s.reason;
    }
    EXPECT_GE(seen.size(), 4u);
    EXPECT_GE(report.scores.size(), 20u);
}

TEST(StressSuite, FindsTheAcosCentrePixel) {
    LITBENCH_EXPECTS_DRIVER("llvmpipe", "acos trap at exact pixels");
    const StressReport report = run("spot/acos|spot/acos-guarded", "spot-on-axis");
    const StressScore& unguarded = score(report, "spot/acos", "spot-on-axis");
    EXPECT_EQ(unguarded.verdict, StressVerdict::broken) << unguarded.reason;
    EXPECT_LE(unguarded.hard_pixels, 9u);  // the pixels on the axis, nothing else
    EXPECT_EQ(unguarded.max_x, 161);        // where the case puts the axis
    EXPECT_EQ(unguarded.max_y, 120);
    EXPECT_EQ(score(report, "spot/acos-guarded", "spot-on-axis").verdict, StressVerdict::robust);
}

TEST(StressSuite, FindsPowZeroZero) {
    LITBENCH_EXPECTS_DRIVER("llvmpipe", "pow(0, 0) result");
    const StressReport report = run("specular/blinn|specular/blinn-guarded", "shininess-0");
    const StressScore& unguarded = score(report, "specular/blinn", "shininess-0");
    EXPECT_EQ(unguarded.verdict, StressVerdict::broken) << unguarded.reason;
    EXPECT_GT(unguarded.hard_pixels, 1000u);  // every back-facing lit pixel
    EXPECT_EQ(score(report, "specular/blinn-guarded", "shininess-0").verdict, StressVerdict::robust);
}

TEST(StressSuite, FindsFogZeroOverZero) {
    const StressReport report = run("fog/linear-z|fog/linear-z-guarded", "fog-min-equals-max");
    EXPECT_TRUE(caught(score(report, "fog/linear-z", "fog-min-equals-max")));
    EXPECT_EQ(score(report, "fog/linear-z-guarded", "fog-min-equals-max").verdict, StressVerdict::robust);
}

TEST(StressSuite, FindsTheToonExtraBand) {
    LITBENCH_EXPECTS_DRIVER("llvmpipe", "toon band trap");
    const StressReport report = run("toon/lecture|toon/lecture-guarded", "toon-facing-light");
    const StressScore& unguarded = score(report, "toon/lecture", "toon-facing-light");
    EXPECT_EQ(unguarded.verdict, StressVerdict::broken) << unguarded.reason;
    EXPECT_GT(unguarded.hard_pixels, 1000u);  // the whole plane faces the light
    EXPECT_EQ(score(report, "toon/lecture-guarded", "toon-facing-light").verdict, StressVerdict::robust);
}

// Toon bands flip on ulp-level differences: a one-ULP light move flips some
// pixels, and every one of them lies on a band edge.
TEST(StressSuite, OneUlpBandFlickerStaysOnBandEdges) {
    const StressReport report = run("toon/lecture-guarded", "toon-levels-256");
    const StressScore& s = score(report, "toon/lecture-guarded", "toon-levels-256");
    EXPECT_GT(s.jitter_changed, 0u);
    EXPECT_EQ(s.jitter_off_edge, 0u);
    EXPECT_EQ(s.verdict, StressVerdict::robust) << s.reason;
}

// Far from the origin, eye-space (camera-relative) shading stays within the
// identical-variant tolerance while world-space shading degrades with distance.
TEST(StressSuite, CameraRelativeShadingHoldsFarFromTheOrigin) {
    const StressReport report = run("space/eye|space/world", "far-1e3|far-1e4|far-1e5|far-1e6");
    const Tolerance identical;
    double previous_world = 0;
    for (const char* name : {"far-1e3", "far-1e4", "far-1e5", "far-1e6"}) {
        const StressScore& eye = score(report, "space/eye", name);
        EXPECT_EQ(eye.verdict, StressVerdict::robust) << name << ": " << eye.reason;
        EXPECT_LE(eye.max_error, identical.max_abs) << name;
        EXPECT_EQ(eye.jitter_changed, 0u) << name;
        const StressScore& world = score(report, "space/world", name);
        EXPECT_GT(world.max_error, previous_world) << name;
        previous_world = world.max_error;
    }
    EXPECT_TRUE(caught(score(report, "space/world", "far-1e5")));
    EXPECT_EQ(score(report, "space/world", "far-1e6").verdict, StressVerdict::broken);
    // One ULP of a float world coordinate at 1e6 is 0.0625: the world form sees the move everywhere.
    EXPECT_GT(score(report, "space/world", "far-1e6").jitter_off_edge, 1000u);
}

// Every claim in the data at once: [stress] robust, `catches` and `holds`.
TEST(StressSuite, EveryExpectationInTheDataHolds) {
    const StressReport report = run_stress(lt::context(), lt::catalogue(), lt::data(), cases(), {});
    EXPECT_EQ(report.cases.size(), cases().size());
    const std::vector<std::string> failures = expectation_failures(report, lt::catalogue());
    for (const std::string& f : failures) ADD_FAILURE() << f;
    std::size_t catches = 0;
    for (const StressCase& c : cases()) catches += c.catches.size();
    EXPECT_GE(catches, 6u);
}

TEST(StressCommand, WritesJsonAndTheImagesOfWhatBroke) {
    const auto dir = lt::temporary_folder("stress-cli");
    const auto result = lt::run_litbench(fmt::format("stress --cases '^toon-facing-light$' --filter '^toon/lecture' --out {} --images {}",
                                                     (dir / "out").string(), (dir / "images").string()));
    ASSERT_EQ(result.exit_code, 0) << result.output;
    EXPECT_NE(result.output.find("toon/lecture-guarded"), std::string::npos) << result.output;
    const nlohmann::json j = nlohmann::json::parse(std::ifstream(dir / "out" / "stress.json"));
    ASSERT_EQ(j["scores"].size(), 2u);
    int unguarded = 0;
    for (const auto& s : j["scores"]) {
        EXPECT_TRUE(s.contains("nan") && s.contains("p99_error") && s.contains("jitter_changed_pixels"));
        if (s["variant"] == "toon/lecture") {
            ++unguarded;
            EXPECT_EQ(s["verdict"], "broken");
        }
    }
    EXPECT_EQ(unguarded, 1);
    EXPECT_EQ(j["variants"].size(), 2u);
    EXPECT_TRUE(std::filesystem::exists(dir / "images" / "toon_lecture@toon-facing-light.png"));
    EXPECT_FALSE(std::filesystem::exists(dir / "images" / "toon_lecture-guarded@toon-facing-light.png"));

    // Nothing to run, or a malformed filter: exit 2 before anything is written.
    const auto none = lt::run_litbench("stress --cases '^toon-facing-light$' --filter '^no-such-variant$' --out " + (dir / "out").string());
    EXPECT_EQ(none.exit_code, 2) << none.output;
    EXPECT_EQ(nlohmann::json::parse(std::ifstream(dir / "out" / "stress.json"))["scores"].size(), 2u);  // kept
    const auto malformed = lt::run_litbench("stress --cases '(' --out " + (dir / "none").string());
    EXPECT_EQ(malformed.exit_code, 2) << malformed.output;
    EXPECT_NE(malformed.output.find("--cases '('"), std::string::npos) << malformed.output;
}

TEST(StressCommand, ReportShowsStressResultsKeptBesideARun) {
    const auto dir = lt::temporary_folder("stress-report") / "run";
    std::filesystem::copy(std::filesystem::path(LITBENCH_TEST_DATA) / "small-run", dir, std::filesystem::copy_options::recursive);
    const auto stressed = lt::run_litbench("stress --cases '^toon-facing-light$' --filter '^toon/' --out " + dir.string());
    ASSERT_EQ(stressed.exit_code, 0) << stressed.output;
    const auto chart = lt::run_litbench("chart " + dir.string());
    ASSERT_EQ(chart.exit_code, 0) << chart.output;
    std::stringstream html;
    html << std::ifstream(dir / "report.html").rdbuf();
    EXPECT_NE(html.str().find("<h2>Numerical stress</h2>"), std::string::npos);
    EXPECT_NE(html.str().find("<td>toon/lecture</td><td>broken</td>"), std::string::npos);
    EXPECT_TRUE(std::filesystem::is_regular_file(dir / "charts" / "stress-verdicts.png"));
    EXPECT_NE(html.str().find("charts/stress-verdicts.png"), std::string::npos);
}
