#include <algorithm>
#include <fstream>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "compare/image_diff.hpp"
#include "core/error.hpp"
#include "draw/light_upload.hpp"
#include "draw/render_case.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;
namespace fs = std::filesystem;

namespace {

constexpr int width = 400, height = 300;

Image render(const std::string& variant, const std::string& scene, std::optional<int> lights = {}, int w = width,
             int h = height) {
    return render_case(lt::context(), lt::catalogue(), lt::data(),
                       {.scene = scene, .variant = variant, .width = w, .height = h, .light_count = lights});
}

bool is_blank(const Image& image) {
    for (std::size_t i = 4; i < image.pixels.size(); ++i)
        if (image.pixels[i] != image.pixels[i % 4]) return false;
    return true;
}

struct Pair {
    std::string a, b, scene;
    Relation relation;
};

// Every declared relation on every scene both variants run on.
std::vector<Pair> related_pairs(RelationKind kind) {
    std::vector<Pair> pairs;
    for (const VariantSpec& v : lt::catalogue().variants())
        for (const Relation& r : v.relations) {
            if (r.kind != kind) continue;
            const VariantSpec& other = lt::catalogue().variant(r.other);
            for (const std::string& scene : v.scenes)
                if (std::ranges::find(other.scenes, scene) != other.scenes.end()) pairs.push_back({v.id, other.id, scene, r});
        }
    return pairs;
}

}  // namespace

TEST(Catalogue, ListJsonHasEveryFamilyAndItsVariants) {
    const auto result = lt::run_litbench("list --json");
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const auto j = nlohmann::json::parse(result.output);
    std::set<std::string> ids;
    for (const auto& v : j["variants"]) ids.insert(v["id"].get<std::string>());
    const std::map<std::string, std::vector<std::string>> required = {
        {"directional", {"directional/branch", "directional/wmul", "directional/separate-directional", "directional/separate-point"}},
        {"directional-gouraud", {"directional/gouraud-branch", "directional/gouraud-wmul", "directional/gouraud-separate-directional",
                                 "directional/gouraud-separate-point"}},
        {"point", {"point/plain", "point/attenuated"}},
        {"multilight", {"multilight/array", "multilight/array-max", "multilight/ubo", "multilight/ssbo", "multilight/separate-ld-ls"}},
        {"interpolation", {"interpolation/gouraud", "interpolation/perfragment"}},
        {"specular", {"specular/phong", "specular/blinn", "specular/blinn-matched"}},
        {"spot", {"spot/acos", "spot/cos", "spot/soft"}},
        {"specialise", {"specialise/uber", "specialise/permutation"}},
        {"toon", {"toon/lecture", "toon/cookbook"}},
        {"fog", {"fog/linear-z", "fog/radial", "fog/exp", "fog/exp2"}},
    };
    for (const auto& [family, variants] : required) {
        const auto families = j["families"].get<std::vector<std::string>>();
        EXPECT_NE(std::ranges::find(families, family), families.end()) << family;
        for (const auto& id : variants) EXPECT_TRUE(ids.contains(id)) << id;
    }
}

TEST(Catalogue, EveryVariantRendersOnEachOfItsScenes) {
    for (const VariantSpec& v : lt::catalogue().variants())
        for (const std::string& scene : v.scenes) {
            const Image image = render(v.id, scene);
            EXPECT_TRUE(lt::all_finite(image)) << v.id << " on " << scene;
            EXPECT_FALSE(is_blank(image)) << v.id << " on " << scene;
        }
}

// The light-count axis at its smallest value and at the largest count the
// storage allows on this device (capped for SSBOs, whose limit is in the
// millions); one more than a storage's capacity is refused before any GL call.
TEST(Catalogue, LightCountAxisRendersAtSmallestAndLargestCount) {
    const GlLimits& limits = lt::context().info().limits;
    int checked = 0;
    for (const VariantSpec& v : lt::catalogue().variants()) {
        const auto axis = v.axes.find("lights");
        if (axis == v.axes.end()) continue;
        const int capacity = light_capacity(v, limits);
        int smallest = capacity;
        for (const auto& text : axis->second) smallest = std::min(smallest, std::stoi(text));
        const int largest = std::min(capacity, 4096);
        for (int count : {smallest, largest}) {
            const Image image = render(v.id, v.scenes.front(), count, 32, 24);
            EXPECT_TRUE(lt::all_finite(image)) << v.id << " with " << count << " lights";
            EXPECT_FALSE(is_blank(image)) << v.id << " with " << count << " lights";
        }
        if (capacity < 4096) {
            EXPECT_THROW(render(v.id, v.scenes.front(), capacity + 1, 32, 24), InputError) << v.id;
        }
        ++checked;
    }
    EXPECT_GE(checked, 5);
}

TEST(Catalogue, IdenticalVariantsAgreeOnFloatOutput) {
    const auto pairs = related_pairs(RelationKind::identical);
    ASSERT_GE(pairs.size(), 8u);
    for (const Pair& p : pairs) {
        const PairVerdict verdict = check_identical(render(p.a, p.scene), render(p.b, p.scene), p.relation.tolerance);
        EXPECT_TRUE(verdict.pass) << p.a << " vs " << p.b << " on " << p.scene << ": " << verdict.reason;
        if (p.relation.tolerance.edge_fraction == 0) {
            EXPECT_LE(verdict.diff.max_abs, p.relation.tolerance.max_abs) << p.a << " vs " << p.b;
        }
    }
}

TEST(Catalogue, DirectionalFormsAgreeWithin1e4) {
    for (const auto& [scene, separate] : {std::pair{"directional", "directional/separate-directional"},
                                          std::pair{"perfragment", "directional/separate-point"}}) {
        const Image branch = render("directional/branch", scene);
        const Image wmul = render("directional/wmul", scene);
        const Image special = render(separate, scene);
        EXPECT_LE(diff_images(branch, wmul, 1e-4).max_abs, 1e-4) << scene;
        EXPECT_LE(diff_images(branch, special, 1e-4).max_abs, 1e-4) << scene;
        EXPECT_LE(diff_images(wmul, special, 1e-4).max_abs, 1e-4) << scene;
    }
}

TEST(Catalogue, AcosAndCosineSpotsDifferOnlyOnTheConeEdge) {
    const Image acos = render("spot/acos", "spot");
    const Image cosine = render("spot/cos", "spot");
    const PairVerdict strict = check_identical(acos, cosine, {.max_abs = 1e-4, .mean_abs = 1e-6, .edge_fraction = 0});
    const PairVerdict edges = check_identical(acos, cosine, {.max_abs = 1e-4, .mean_abs = 1e-6, .edge_fraction = 0.001});
    EXPECT_TRUE(edges.pass) << edges.reason;
    // Any pixel over the tolerance must be one the edge rule accepted.
    EXPECT_EQ(strict.diff.pixels_over, edges.edge_pixels) << strict.reason;
}

TEST(Catalogue, MustDifferPairsDiffer) {
    const auto pairs = related_pairs(RelationKind::must_differ);
    ASSERT_GE(pairs.size(), 6u);
    for (const Pair& p : pairs) {
        const PairVerdict verdict = check_must_differ(render(p.a, p.scene), render(p.b, p.scene));
        EXPECT_TRUE(verdict.pass) << p.a << " vs " << p.b << " on " << p.scene << ": " << verdict.reason;
    }
    EXPECT_TRUE(check_must_differ(render("interpolation/gouraud", "gouraud"), render("interpolation/perfragment", "gouraud")).pass);
    EXPECT_TRUE(check_must_differ(render("specular/phong", "perfragment"), render("specular/blinn", "perfragment")).pass);
}

TEST(Catalogue, NonApplicableVariantIsSkippedWithTheReason) {
    const auto why = why_not_applicable(lt::catalogue().variant("spot/cos"), lt::catalogue().scene("perfragment"));
    ASSERT_TRUE(why.has_value());
    EXPECT_NE(why->find("point light"), std::string::npos) << *why;
    const auto result = lt::run_litbench("render --variant spot/cos --scene perfragment -o /tmp/litbench-never.png");
    EXPECT_EQ(result.exit_code, 2);
    EXPECT_NE(result.output.find("shades only spot"), std::string::npos) << result.output;
}

// The README's example: a new variant that reuses existing GLSL is one file.
TEST(Catalogue, VariantFromAnExtraFolderNeedsNoCode) {
    const auto folder = lt::temporary_folder("extra-variants");
    fs::create_directories(folder / "mine");
    std::ofstream(folder / "mine/phong-branch.toml") << R"(# Phong specular with the lecture's branch on w.
family = "mine"
description = "Phong with the if on w"
scenes = ["perfragment"]
vertex = "perfragment.vert"
fragment = "perfragment.frag"

[slots]
light_vector = "light_vector/branch.glsl"
specular = "specular/phong.glsl"

[[relation]]
kind = "identical"
with = ["specular/phong"]
)";
    const Catalogue catalogue = load_catalogue(lt::data(), {folder});
    const VariantSpec& mine = catalogue.variant("mine/phong-branch");
    EXPECT_EQ(mine.family, "mine");
    const Image a = render_case(lt::context(), catalogue, lt::data(), {.scene = "perfragment", .variant = "mine/phong-branch"});
    const Image b = render_case(lt::context(), catalogue, lt::data(), {.scene = "perfragment", .variant = "specular/phong"});
    EXPECT_TRUE(check_identical(a, b, {}).pass);
    const auto listed = lt::run_litbench("--variants " + folder.string() + " list --family mine");
    EXPECT_EQ(listed.exit_code, 0) << listed.output;
    EXPECT_NE(listed.output.find("mine/phong-branch"), std::string::npos) << listed.output;
}
