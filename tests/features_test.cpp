#include <gtest/gtest.h>

#include "spec/scene_features.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

SceneFeatures features_of(const std::string& scene) {
    const SceneSpec spec = lt::catalogue().scene(scene);
    return scene_features(spec, scene_lights(spec, std::nullopt));
}

}  // namespace

// What each shipped scene file says, read by hand from variants/scenes/.
TEST(SceneFeatures, DerivedForEveryShippedScene) {
    const std::map<std::string, SceneFeatures> expected = {
        {"directional", {.directional_lights = 1, .specular = true}},
        {"fog", {.point_lights = 1, .fog = true, .specular = false}},
        {"gouraud", {.point_lights = 1, .specular = true}},
        {"multilight", {.point_lights = 5, .specular = true}},
        {"perfragment", {.point_lights = 1, .specular = true}},
        {"pointlight", {.point_lights = 1, .attenuation = true, .specular = true}},
        {"spot", {.spot_lights = 1, .specular = true}},
        {"toon", {.point_lights = 1, .specular = false}},
        {"lightfield", {.point_lights = 16, .attenuation = true, .specular = true}},
    };
    ASSERT_EQ(lt::catalogue().scenes().size(), expected.size()) << "a new scene needs its expected features here";
    for (const auto& [scene, features] : expected) EXPECT_EQ(features_of(scene), features) << scene;
}

TEST(SceneFeatures, LightCountAxisChangesTheCount) {
    const SceneSpec spec = lt::catalogue().scene("multilight");
    EXPECT_EQ(scene_features(spec, scene_lights(spec, 64)).point_lights, 64);
    EXPECT_FALSE(scene_features(spec, scene_lights(spec, 0)).specular) << "no light, nothing to reflect";
}

TEST(SceneFeatures, DefinesCarryEveryFeature) {
    const Defines d = feature_defines({.spot_lights = 2, .fog = true});
    const std::map<std::string, std::string> m(d.begin(), d.end());
    EXPECT_EQ(m.at("FEATURE_SPOT"), "1");
    EXPECT_EQ(m.at("FEATURE_FOG"), "1");
    EXPECT_EQ(m.at("FEATURE_POINT"), "0");
    EXPECT_EQ(m.at("FEATURE_SPECULAR"), "0");
    EXPECT_EQ(m.size(), 6u);
}
