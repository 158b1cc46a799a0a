// TOML allows nan and inf wherever a number goes, and JSON numbers can be past
// the double range or not integers where an integer is due: every reader
// refuses them, naming the file and the key.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "results/run_results.hpp"
#include "spec/scene_spec.hpp"
#include "spec/stress_case.hpp"
#include "spec/variant_spec.hpp"
#include "test_support.hpp"

namespace fs = std::filesystem;
namespace lt = litbench::testing;
using namespace litbench;

namespace {

fs::path write(const fs::path& file, const std::string& text) {
    std::ofstream(file) << text;
    return file;
}

// The shipped directional scene with one substitution, loaded.
SceneSpec directional_with(const std::string& from, const std::string& to) {
    std::string text = lt::read_text(lt::data().scenes() / "directional.toml");
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    text.replace(at, from.size(), to);
    return load_scene(write(lt::temporary_folder("finite") / "scene.toml", text));
}

std::string scene_error(const std::string& from, const std::string& to) {
    try {
        (void)directional_with(from, to);
    } catch (const InputError& e) {
        return e.what();
    }
    return "accepted: " + to;
}

}  // namespace

TEST(FiniteNumbers, NanAndInfInASceneNameTheFileLineAndKey) {
    EXPECT_NE(scene_error("direction = [1, 0, 0]", "direction = [nan, 1, 1]")
                  .find("scene.toml:20: key 'light[0].direction': must be a finite number"),
              std::string::npos);
    EXPECT_NE(scene_error("l = 0.8", "l = inf").find("key 'light[0].l': must be a finite number"), std::string::npos);
    EXPECT_NE(scene_error("fovy_deg = 70", "fovy_deg = -inf").find("key 'camera.fovy_deg'"), std::string::npos);
    EXPECT_NE(scene_error("shininess = 180", "shininess = nan").find("key 'mesh[0].material.shininess'"), std::string::npos);
    // Past the float range a value would turn to inf on the GPU.
    EXPECT_NE(scene_error("l = 0.8", "l = 1e39").find("within float range"), std::string::npos);
    EXPECT_NE(scene_error("sides = 50", "sides = 10000000000").find("key 'mesh[0].shape.sides': 10000000000 is out of range"),
              std::string::npos);
}

TEST(FiniteNumbers, HugeButFiniteValuesStayValid) {
    EXPECT_FLOAT_EQ(directional_with("l = 0.8", "l = 1e38").lights[0].ld.x, 1e38f);
    EXPECT_NO_THROW((void)load_stress_case(lt::data().stress_cases() / "intensity-max.toml", lt::catalogue()));
}

TEST(FiniteNumbers, VariantAxesParamsAndDefinesRefuseNan) {
    const auto dir = lt::temporary_folder("finite-variant");
    const std::string head = "family = \"x\"\nscenes = [\"perfragment\"]\nvertex = \"perfragment.vert\"\nfragment = \"perfragment.frag\"\n";
    const auto error = [&](const std::string& tail) {
        try {
            (void)load_variant(write(dir / "v.toml", head + tail), dir, lt::data().shaders());
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return "accepted: " + tail;
    };
    EXPECT_NE(error("[params]\nlevels = nan\n").find("v.toml:6: key 'params.levels': must be a finite number"), std::string::npos);
    EXPECT_NE(error("[params]\nlevels = { value = 1, max = inf }\n").find("key 'params.levels.max'"), std::string::npos);
    EXPECT_NE(error("[params]\nlevels = 2\n[axes]\nlevels = [1, nan]\n").find("v.toml:8: key 'axes.levels': must be a finite"),
              std::string::npos);
    EXPECT_NE(error("[defines]\nSCALE = inf\n").find("key 'defines.SCALE': must be a finite"), std::string::npos);
}

TEST(FiniteNumbers, StressCaseOverridesAndParamsRefuseNan) {
    const auto dir = lt::temporary_folder("finite-stress");
    const std::string head = "description = \"x\"\nscene = \"toon\"\n";
    for (const auto& [tail, key] : std::vector<std::pair<std::string, std::string>>{
             {"[params]\ntoon_levels = nan\n", "key 'params.toon_levels'"},
             {"[[overrides.light]]\nl = -nan\n", "key 'light[0].l'"},
             {"[tolerance]\nmax_abs = inf\n", "key 'tolerance.max_abs'"}}) {
        try {
            (void)load_stress_case(write(dir / "case.toml", head + tail), lt::catalogue());
            ADD_FAILURE() << "accepted: " << tail;
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find(key + ": must be a finite number"), std::string::npos) << e.what();
        }
    }
}

TEST(FiniteNumbers, ResultsFileRefusesOverflowAndUncheckedIntegers) {
    nlohmann::json good = nlohmann::json::parse(lt::read_text(fs::path(LITBENCH_TEST_DATA) / "small-run/results.json"));
    ASSERT_NO_THROW((void)from_json(good, "good.json"));
    const auto error = [&](const std::string& key, const std::string& value) {
        std::string text = good.dump();
        // The first aggregate entry's value, spelled as raw JSON so that 1e999 reaches the parser.
        const std::string needle = "\"" + key + "\":";
        const auto aggregate = text.find("\"run_type\":\"aggregate\"");
        const auto at = text.rfind('{', aggregate);
        const auto key_at = text.find(needle, at);
        const auto end = text.find_first_of(",}", key_at + needle.size());
        text.replace(key_at + needle.size(), end - key_at - needle.size(), value);
        try {
            (void)read_results(write(lt::temporary_folder("finite-results") / "results.json", text));
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return "accepted " + key + " = " + value;
    };
    EXPECT_NE(error("real_time", "1e999").find("results.json: [json.exception.out_of_range.406] number overflow parsing '1e999'"),
              std::string::npos);
    EXPECT_NE(error("ratio", "-1e400").find("number overflow"), std::string::npos);
    EXPECT_NE(error("width", "1e10").find("key 'width' must be an integer"), std::string::npos);
    EXPECT_NE(error("outliers", "-3").find("key 'outliers' must be an integer"), std::string::npos);
    EXPECT_NE(error("width", "\"wide\"").find("key 'width' has the wrong type"), std::string::npos);
    // Set in the parsed tree: noise_history is an array, and a NaN can only come from code, not from a file.
    const auto tree_error = [&](const char* key, const nlohmann::json& value) {
        nlohmann::json changed = good;
        for (auto& e : changed["benchmarks"])
            if (e["run_type"] == "aggregate") e[key] = value;
        try {
            (void)from_json(changed, "tree.json");
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string("accepted ") + key;
    };
    EXPECT_NE(tree_error("noise_history", {{1, 2, 3}}).find("noise_history[0] must be a pair [a, b]"), std::string::npos);
    EXPECT_NE(tree_error("noise_history", {{1, "x"}}).find("noise_history[0] has the wrong type (string)"), std::string::npos);
    EXPECT_NE(tree_error("mean", std::nan("")).find("key 'mean' must be a finite number"), std::string::npos);
    EXPECT_NE(tree_error("aggregate_name", 7).find("key 'aggregate_name' has the wrong type (number)"), std::string::npos);
    // A perfect PSNR is written as null and still reads back as infinity.
    EXPECT_EQ(error("ref_psnr_db", "null").rfind("accepted", 0), 0u);
}
