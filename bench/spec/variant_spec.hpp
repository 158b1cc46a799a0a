#pragma once
// A variant as its TOML file declares it: which GLSL to assemble, how lights
// are stored, which scenes it applies to, and how it relates to other variants.
// Its id is its path under variants/ without ".toml" (e.g. "directional/wmul").
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "core/name_table.hpp"
#include "spec/shader_inputs.hpp"
#include "spec/scene_spec.hpp"

namespace litbench {

// How light values reach the shader; each kind is a different upload path.
enum class LightStorage { uniform, uniform_array, ubo, ssbo };

// Per-draw light culling ([lights] cull): budget drops lights whose summed
// reach stays under 1/256 (any attenuation); range drops lights whose
// windowed attenuation (attenuation/windowed.glsl) is zero over the mesh.
// What a variant can need of a scene ([requires]).
enum class SceneFeature { fog, light_ring, spot };
const char* to_string(SceneFeature feature);

enum class LightCulling { none, budget, range };
inline constexpr NamedValue<LightCulling> light_culling_names[] = {
    {LightCulling::none, "none"}, {LightCulling::budget, "budget"}, {LightCulling::range, "range"}};

enum class RelationKind { identical, approximates, must_differ };

struct Tolerance {
    // docs/shading.md, Image comparison: identical-by-math variants on float targets.
    double max_abs = 1e-4;
    double mean_abs = 1e-6;
    // Discontinuities (band and cone edges): a pixel over max_abs passes when
    // its 3x3 neighbourhood in the other image holds its value, up to this
    // fraction of all pixels. 0: no such allowance.
    double edge_fraction = 0;
};

struct Relation {
    RelationKind kind;
    std::string other;  // variant id
    Tolerance tolerance;
    std::string file_line;  // where it was declared, for error messages
};

// A knob injected as an UPPERCASE #define, with the range it is valid in.
struct VariantParam {
    double value = 0;
    double min = -1e300, max = 1e300;

    bool outside(double v) const { return v < min || v > max; }
};

struct VariantSpec {
    std::string id;
    std::filesystem::path file;
    std::string family;
    std::string description;
    std::vector<std::string> scenes;  // scene names it runs on by default
    std::string vertex, fragment;     // stage files under shaders/
    SlotFiles slots;
    Defines defines;
    LightStorage storage = LightStorage::uniform;
    std::string lights_name = "Light";  // GLSL struct instance or array name
    int vec4s_per_light = 4;            // default-block cost, for the light-count limit
    LightCulling cull_lights = LightCulling::none;
    // Lights reach the shader in float world coordinates rather than eye space
    // ([lights] space = "world"): the world-space formulation.
    bool world_space = false;
    std::vector<LightKind> light_kinds{LightKind::directional, LightKind::point};  // what it can shade
    std::vector<SceneFeature> requires_features;
    std::map<std::string, VariantParam> params;                     // injected as UPPERCASE defines
    std::map<std::string, std::vector<std::string>> axes;          // sweep axes and their values
    std::vector<Relation> relations;
    bool may_be_blank = false;
    // [stress]: a guarded form claims to stay robust on every stress case it
    // applies to, within this tolerance of the float64 reference.
    bool stress_robust = false;
    std::optional<Tolerance> stress_tolerance;
    bool baseline = false;  // the member other variants of its comparison group are measured against
};

VariantSpec load_variant(const std::filesystem::path& file, const std::filesystem::path& variants_root,
                         const std::filesystem::path& shader_root);

class TableReader;
// `{ max_abs = .., mean_abs = .., edge_fraction = .. }`, unset keys from `defaults`.
Tolerance read_tolerance(const TableReader& t, Tolerance defaults);

const char* to_string(LightStorage storage);
const char* to_string(RelationKind kind);

}  // namespace litbench
