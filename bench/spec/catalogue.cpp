#include "spec/catalogue.hpp"

#include <algorithm>
#include <cstdlib>
#include <set>

#include <fmt/format.h>

#include "core/error.hpp"
#include "core/nearest.hpp"

namespace litbench {

namespace fs = std::filesystem;

std::vector<fs::path> toml_files(const fs::path& folder, const std::vector<fs::path>& skip) {
    std::vector<fs::path> files;
    if (!fs::is_directory(folder)) throw InputError(fmt::format("{}: data folder does not exist", folder.string()));
    for (const auto& entry : fs::recursive_directory_iterator(folder)) {
        if (!entry.is_regular_file() || entry.path().extension() != ".toml") continue;
        if (std::ranges::any_of(skip, [&](const fs::path& s) { return entry.path().string().starts_with(s.string() + "/"); }))
            continue;
        files.push_back(entry.path());
    }
    std::ranges::sort(files);  // stable ids and order whatever the filesystem's
    return files;
}

namespace {

void check_relations(const std::vector<VariantSpec>& variants) {
    std::set<std::string> ids;
    for (const auto& v : variants)
        if (!ids.insert(v.id).second) throw InputError(fmt::format("{}: variant id '{}' is defined twice", v.file.string(), v.id));
    for (const auto& v : variants)
        for (const auto& r : v.relations) {
            if (!ids.contains(r.other))
                throw InputError(fmt::format("{}: relation {} names variant '{}', which does not exist", r.file_line,
                                             to_string(r.kind), r.other));
            if (r.other == v.id) throw InputError(fmt::format("{}: a variant cannot relate to itself", r.file_line));
        }
}

}  // namespace

DataPaths data_paths(const std::string& override_root) {
    if (!override_root.empty()) return {override_root};
    if (const char* env = std::getenv("LITBENCH_DATA"); env && *env) return {env};
    return {LITBENCH_DATA_DIR};
}

fs::path absolute_folder(const fs::path& folder) { return fs::weakly_canonical(fs::absolute(folder)); }

std::string data_option(const DataPaths& paths) {
    const fs::path root = absolute_folder(paths.root);
    return root == absolute_folder(LITBENCH_DATA_DIR) ? "" : root.string();
}

Catalogue::Catalogue(std::vector<VariantSpec> variants, std::vector<SceneSpec> scenes)
    : variants_(std::move(variants)), scenes_(std::move(scenes)) {}

const VariantSpec& Catalogue::variant(const std::string& id) const {
    const auto it = std::ranges::find_if(variants_, [&](const VariantSpec& v) { return v.id == id; });
    if (it != variants_.end()) return *it;
    std::string near;
    std::vector<std::string> ids;
    for (const auto& v : variants_) {
        ids.push_back(v.id);
        if (v.id.find(id) != std::string::npos) near += "\n  " + v.id;
    }
    if (const std::string typo = did_you_mean(id, ids); !typo.empty()) throw InputError(fmt::format("unknown variant '{}'{}", id, typo));
    throw InputError(fmt::format("unknown variant '{}'{}", id,
                                 near.empty() ? "; `litbench list` shows the catalogue" : "; did you mean one of:" + near));
}

SceneSpec Catalogue::scene(const std::string& name_or_path) const {
    const auto it = std::ranges::find_if(scenes_, [&](const SceneSpec& s) { return s.name == name_or_path; });
    if (it != scenes_.end()) return *it;
    if (name_or_path.ends_with(".toml") || name_or_path.find('/') != std::string::npos) return load_scene(name_or_path);
    std::string known;
    for (const auto& s : scenes_) known += " " + s.name;
    throw InputError(fmt::format("unknown scene '{}'; shipped scenes:{}", name_or_path, known));
}

std::vector<std::string> Catalogue::families() const {
    std::vector<std::string> out;
    for (const auto& v : variants_)
        if (std::ranges::find(out, v.family) == out.end()) out.push_back(v.family);
    return out;
}

Catalogue load_catalogue(const DataPaths& paths, const std::vector<fs::path>& extra_variant_dirs) {
    std::vector<SceneSpec> scenes;
    for (const auto& file : toml_files(paths.scenes())) scenes.push_back(load_scene(file));
    std::vector<VariantSpec> variants;
    for (const auto& file : toml_files(paths.variants(), {paths.scenes(), paths.stress_cases(), paths.anchor()}))
        variants.push_back(load_variant(file, paths.variants(), paths.shaders()));
    for (const auto& dir : extra_variant_dirs)
        for (const auto& file : toml_files(dir)) variants.push_back(load_variant(file, dir, paths.shaders()));
    check_relations(variants);
    for (const auto& v : variants)
        for (const auto& s : v.scenes)
            if (std::ranges::none_of(scenes, [&](const SceneSpec& scene) { return scene.name == s; }))
                throw InputError(fmt::format("{}: key 'scenes': scene '{}' does not exist in {}", v.file.string(), s,
                                             paths.scenes().string()));
    Catalogue catalogue(std::move(variants), std::move(scenes));
    for (const auto& s : catalogue.scenes())
        if (!s.variant.empty()) (void)catalogue.variant(s.variant);
    return catalogue;
}

AnchorSpec load_anchor(const DataPaths& paths) {
    return {load_variant(paths.anchor() / "variant.toml", paths.variants(), paths.shaders()), load_scene(paths.anchor() / "scene.toml")};
}

namespace {

bool has_feature(const SceneSpec& scene, SceneFeature feature) {
    switch (feature) {
    case SceneFeature::fog: return scene.fog.enabled;
    case SceneFeature::light_ring: return scene.light_ring.has_value();
    case SceneFeature::spot: return std::ranges::any_of(scene.lights, [](const LightSpec& l) { return l.kind == LightKind::spot; });
    }
    return false;
}

}  // namespace

std::optional<std::string> why_not_applicable(const VariantSpec& variant, const SceneSpec& scene) {
    for (const LightSpec& light : scene_lights(scene, std::nullopt)) {
        if (std::ranges::find(variant.light_kinds, light.kind) != variant.light_kinds.end()) continue;
        std::vector<std::string> shaded;
        for (const LightKind kind : variant.light_kinds) shaded.emplace_back(to_string(kind));
        return fmt::format("scene '{}' has a {} light and variant '{}' shades only {}", scene.name, to_string(light.kind), variant.id,
                           fmt::join(shaded, ", "));
    }
    for (const SceneFeature feature : variant.requires_features) {
        if (!has_feature(scene, feature))
            return fmt::format("variant '{}' needs {} and scene '{}' has none", variant.id, to_string(feature), scene.name);
    }
    return std::nullopt;
}

}  // namespace litbench
