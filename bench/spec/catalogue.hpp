#pragma once
// Every variant and scene found under the data root, loaded and
// cross-checked before any GL work. Files are discovered, never registered.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "spec/scene_spec.hpp"
#include "spec/variant_spec.hpp"

namespace litbench {

struct DataPaths {
    std::filesystem::path root;
    std::filesystem::path shaders() const { return root / "shaders"; }
    std::filesystem::path variants() const { return root / "variants"; }
    std::filesystem::path scenes() const { return root / "variants" / "scenes"; }
    std::filesystem::path stress_cases() const { return root / "variants" / "stress"; }
    std::filesystem::path anchor() const { return root / "variants" / "anchor"; }
};

// --data, else $LITBENCH_DATA, else the source tree litbench was built from.
DataPaths data_paths(const std::string& override_root = {});

// A folder as a command line run from any directory names it: absolute,
// without `.`, `..` or links.
std::filesystem::path absolute_folder(const std::filesystem::path& folder);

// The root as a command line names it to `--data` (absolute_folder): empty
// for the source tree litbench was built from, which needs no option.
std::string data_option(const DataPaths& paths);

class Catalogue {
public:
    Catalogue(std::vector<VariantSpec> variants, std::vector<SceneSpec> scenes);

    const std::vector<VariantSpec>& variants() const { return variants_; }
    const std::vector<SceneSpec>& scenes() const { return scenes_; }
    const VariantSpec& variant(const std::string& id) const;
    // A shipped scene name, or a path to a scene file.
    SceneSpec scene(const std::string& name_or_path) const;
    std::vector<std::string> families() const;

private:
    std::vector<VariantSpec> variants_;
    std::vector<SceneSpec> scenes_;
};

// Every *.toml under `folder` except those under `skip`, sorted.
std::vector<std::filesystem::path> toml_files(const std::filesystem::path& folder,
                                              const std::vector<std::filesystem::path>& skip = {});

// variants/**/*.toml (outside variants/scenes and variants/stress) and variants/scenes/*.toml;
// `extra_variant_dirs` add user folders whose files get ids relative to them.
Catalogue load_catalogue(const DataPaths& paths, const std::vector<std::filesystem::path>& extra_variant_dirs = {});

// The anchor workload (variants/anchor/variant.toml and scene.toml): measured
// beside every group, never a case of the catalogue.
struct AnchorSpec {
    VariantSpec variant;
    SceneSpec scene;
};
AnchorSpec load_anchor(const DataPaths& paths);

// Why `variant` cannot draw `scene` (a spot variant on a scene without a spot
// light), or nothing when it can.
std::optional<std::string> why_not_applicable(const VariantSpec& variant, const SceneSpec& scene);

}  // namespace litbench
