#include "spec/scene_spec.hpp"

#include <cmath>
#include <numbers>

#include <fmt/core.h>
#include <glm/geometric.hpp>

#include "core/error.hpp"
#include "spec/toml_reader.hpp"

namespace litbench {
namespace {

struct ShapeParam {
    const char* name;
    double fallback;
    double minimum;
    bool integral;
};

constexpr NamedValue<RingLayout> layout_names[] = {{RingLayout::ring, "ring"}, {RingLayout::fibonacci, "fibonacci"}};
constexpr NamedValue<ShapeKind> shape_names[] = {{ShapeKind::torus, "torus"},
                                                 {ShapeKind::sphere, "sphere"},
                                                 {ShapeKind::plane, "plane"},
                                                 {ShapeKind::teapot, "teapot"},
                                                 {ShapeKind::obj, "obj"}};

// Each kind's parameters. Defaults are the cookbook's; minimums keep every
// generator well defined.
std::vector<ShapeParam> shape_params(ShapeKind kind) {
    switch (kind) {
    case ShapeKind::torus:
        return {{"outer_radius", 0.7, 1e-6, false}, {"inner_radius", 0.3, 1e-6, false}, {"sides", 50, 3, true}, {"rings", 50, 3, true}};
    case ShapeKind::sphere: return {{"radius", 1, 1e-6, false}, {"slices", 40, 3, true}, {"stacks", 20, 2, true}};
    case ShapeKind::plane: return {{"xsize", 10, 1e-6, false}, {"zsize", 10, 1e-6, false}, {"xdivs", 1, 1, true}, {"zdivs", 1, 1, true}};
    case ShapeKind::teapot: return {{"grid", 14, 1, true}};
    case ShapeKind::obj: return {};
    }
    return {};
}

ShapeSpec read_shape(const TableReader& t) {
    ShapeSpec shape;
    shape.kind = t.named("kind", shape_names, "shape");
    for (const ShapeParam& p : shape_params(shape.kind)) {
        const double value = p.integral ? t.integer(p.name, static_cast<int>(p.fallback)) : t.number(p.name, p.fallback);
        if (value < p.minimum) t.fail(p.name, fmt::format("must be at least {}, got {}", p.minimum, value));
        shape.params[p.name] = value;
    }
    if (shape.kind == ShapeKind::obj) {
        shape.obj_file = t.file().parent_path() / t.string("file");
        if (!std::filesystem::is_regular_file(shape.obj_file))
            t.fail("file", fmt::format("OBJ file '{}' does not exist", shape.obj_file.string()));
    }
    t.finish();
    return shape;
}

glm::vec3 non_negative(const TableReader& t, std::string_view key, glm::vec3 fallback) {
    const glm::vec3 v = t.vec3(key, fallback);
    if (v.x < 0 || v.y < 0 || v.z < 0) t.fail(key, "components must not be negative");
    return v;
}

Material read_material(const TableReader& t) {
    Material m;
    m.ka = non_negative(t, "ka", m.ka);
    m.kd = non_negative(t, "kd", m.kd);
    m.ks = non_negative(t, "ks", m.ks);
    m.shininess = static_cast<float>(t.number("shininess", m.shininess));
    if (m.shininess < 0) t.fail("shininess", "must not be negative");
    t.finish();
    return m;
}

MeshSpec read_mesh(const TableReader& t) {
    MeshSpec mesh;
    const auto shape = t.table("shape");
    if (!shape) t.fail("shape", "is required, e.g. shape = { kind = \"torus\" }");
    mesh.shape = read_shape(*shape);
    mesh.transform.translate = t.vec3("translate", mesh.transform.translate);
    mesh.transform.rotate_deg = t.vec3("rotate_deg", mesh.transform.rotate_deg);
    mesh.transform.scale = t.vec3("scale", mesh.transform.scale);
    if (glm::any(glm::equal(mesh.transform.scale, glm::vec3(0)))) t.fail("scale", "components must not be zero");
    if (const auto material = t.table("material")) mesh.material = read_material(*material);
    mesh.normal_scale = static_cast<float>(t.number("normal_scale", mesh.normal_scale));
    t.finish();
    return mesh;
}

void read_intensities(const TableReader& t, LightSpec& light) {
    light.la = non_negative(t, "la", light.la);
    const glm::vec3 l = non_negative(t, "l", glm::vec3(1));
    light.ld = non_negative(t, "ld", l);
    light.ls = non_negative(t, "ls", l);
    light.attenuation = non_negative(t, "attenuation", light.attenuation);
    if (light.attenuation == glm::vec3(0)) t.fail("attenuation", "Kc, Kl and Kq cannot all be zero");
}

LightSpec read_light(const TableReader& t) {
    LightSpec light;
    light.kind = t.named("kind", light_kind_names, "light kind");
    if (light.kind == LightKind::directional) {
        light.position = t.vec3("direction");
        if (glm::length(light.position) == 0) t.fail("direction", "must not be zero");
    } else {
        light.position = t.vec3("position");
    }
    read_intensities(t, light);
    if (light.kind == LightKind::spot) {
        light.spot_target = t.vec3("target", light.spot_target);
        if (light.spot_target == light.position) t.fail("target", "must differ from the spot's position");
        light.spot_exponent = static_cast<float>(t.number("exponent", light.spot_exponent));
        light.spot_cutoff_deg = static_cast<float>(t.number("cutoff_deg", light.spot_cutoff_deg));
        light.spot_inner_deg = static_cast<float>(t.number("inner_deg", light.spot_cutoff_deg * 0.8));
        if (light.spot_cutoff_deg < 0 || light.spot_cutoff_deg > 90) t.fail("cutoff_deg", "must be within [0, 90]");
        if (light.spot_inner_deg < 0 || light.spot_inner_deg > light.spot_cutoff_deg)
            t.fail("inner_deg", "must be within [0, cutoff_deg]");
    }
    t.finish();
    return light;
}

LightRingSpec read_light_ring(const TableReader& t) {
    LightRingSpec ring;
    ring.layout = t.named("layout", layout_names, "light ring layout", ring.layout);
    ring.count = t.integer("count", ring.count);
    if (ring.count < 0) t.fail("count", "must not be negative");
    ring.center = t.vec3("center", ring.center);
    ring.radius = static_cast<float>(t.number("radius", ring.radius));
    ring.height = static_cast<float>(t.number("height", ring.height));
    if (t.has("colors")) ring.colors = t.vec3s("colors");
    if (ring.colors.empty()) t.fail("colors", "needs at least one colour");
    ring.ambient_scale = static_cast<float>(t.number("ambient_scale", ring.ambient_scale));
    ring.attenuation = non_negative(t, "attenuation", ring.attenuation);
    t.finish();
    return ring;
}

FogSpec read_fog(const TableReader& t) {
    FogSpec fog;
    fog.enabled = true;
    fog.min_dist = static_cast<float>(t.number("min_dist", fog.min_dist));
    fog.max_dist = static_cast<float>(t.number("max_dist", fog.max_dist));
    fog.density = static_cast<float>(t.number("density", fog.density));
    fog.color = t.vec3("color", fog.color);
    t.finish();
    return fog;
}

CameraSpec read_camera(const TableReader& t) {
    CameraSpec c;
    c.eye = t.vec3("eye", c.eye);
    c.center = t.vec3("center", c.center);
    c.up = t.vec3("up", c.up);
    c.fovy_deg = static_cast<float>(t.number("fovy_deg", c.fovy_deg));
    c.near = static_cast<float>(t.number("near", c.near));
    c.far = static_cast<float>(t.number("far", c.far));
    if (c.eye == c.center) t.fail("center", "must differ from eye");
    if (c.fovy_deg <= 0 || c.fovy_deg >= 180) t.fail("fovy_deg", "must be within (0, 180)");
    if (c.near <= 0 || c.far <= c.near) t.fail("far", "needs 0 < near < far");
    t.finish();
    return c;
}

}  // namespace

SceneSpec load_scene(const std::filesystem::path& file) { return load_scene(TableReader::parse_file(file), file); }

SceneSpec load_scene(const toml::table& root, const std::filesystem::path& file) {
    const TableReader t(root, file);
    SceneSpec scene;
    scene.name = file.stem().string();
    scene.file = file;
    scene.description = t.string("description", "");
    scene.variant = t.string("variant");
    scene.clear_color = t.vec3("clear_color", scene.clear_color);
    scene.origin = t.dvec3("origin", scene.origin);
    if (const auto camera = t.table("camera")) scene.camera = read_camera(*camera);
    for (const TableReader& m : t.tables("mesh")) scene.meshes.push_back(read_mesh(m));
    for (const TableReader& l : t.tables("light")) scene.lights.push_back(read_light(l));
    if (const auto ring = t.table("light_ring")) scene.light_ring = read_light_ring(*ring);
    if (const auto fog = t.table("fog")) scene.fog = read_fog(*fog);
    if (scene.meshes.empty()) t.fail("mesh", "a scene needs at least one [[mesh]]");
    t.finish();
    return scene;
}

namespace {

glm::vec3 ring_position(const LightRingSpec& ring, int i, int count) {
    if (ring.layout == RingLayout::ring) {
        const float a = 2 * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(count);
        return ring.center + glm::vec3(ring.radius * std::cos(a), ring.height, ring.radius * std::sin(a));
    }
    // Fibonacci sphere: evenly spread, deterministic for every count.
    const float golden = std::numbers::pi_v<float> * (3 - std::sqrt(5.0f));
    const float y = 1 - 2 * (static_cast<float>(i) + 0.5f) / static_cast<float>(count);
    const float r = std::sqrt(std::max(0.0f, 1 - y * y));
    const float a = golden * static_cast<float>(i);
    return ring.center + ring.radius * glm::vec3(r * std::cos(a), y, r * std::sin(a));
}

}  // namespace

std::vector<LightSpec> scene_lights(const SceneSpec& scene, std::optional<int> light_count) {
    std::vector<LightSpec> lights = scene.lights;
    if (!scene.light_ring) return lights;
    const LightRingSpec& ring = *scene.light_ring;
    const int count = light_count.value_or(ring.count);
    for (int i = 0; i < count; ++i) {
        LightSpec light;
        light.kind = LightKind::point;
        light.position = ring_position(ring, i, count);
        light.ld = light.ls = ring.colors[static_cast<std::size_t>(i) % ring.colors.size()];
        light.la = ring.ambient_scale * light.ld;
        light.attenuation = ring.attenuation;
        lights.push_back(light);
    }
    return lights;
}

}  // namespace litbench
