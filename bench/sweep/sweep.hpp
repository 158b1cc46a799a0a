#pragma once
// From the catalogue and the command line to concrete cases: each variant on
// each of its scenes times the cartesian product of its axes, narrowed by
// --filter, overridden by --axis / --set, split by --shard. Ids are stable
// and say everything that defines a case.
#include <map>
#include <string>
#include <vector>

#include "draw/render_case.hpp"
#include "gl/context.hpp"
#include "sweep/shard.hpp"

namespace litbench {

struct SweepOptions {
    std::string filter;                                       // regex on case ids
    std::string family;                                       // only this family's variants; empty: all
    std::map<std::string, std::vector<std::string>> axes;     // --axis name=v1,v2: replaces the variants' values
    std::map<std::string, std::string> sets;                  // --set name=value: one value for every case
    int width = 800, height = 600;                            // unless a size axis says otherwise
    Shard shard;
};

struct SweepCase {
    std::string id;     // "multilight/ubo@multilight/lights=8"
    std::string group;  // cases compared with each other: family, scene and axis values
    const VariantSpec* variant = nullptr;
    std::map<std::string, std::string> axes;
    RenderCase request;
};

struct SkippedCase {
    std::string id;
    std::string reason;
    bool operator==(const SkippedCase&) const = default;
};

struct Sweep {
    std::vector<SweepCase> cases;  // sorted by group, then id
    std::vector<SkippedCase> skipped;
};

// One axis value into a case: lights, tessellation, size ("WxH") or a variant parameter.
void apply_axis_value(RenderCase& c, const std::string& name, const std::string& value, const std::string& what);

// Limits no light count exceeds: the sweep as listed without a device (run --list).
inline constexpr GlLimits unbounded_limits{.max_uniform_components_fragment = 1 << 30,
                                           .max_uniform_components_vertex = 1 << 30,
                                           .max_uniform_block_size = 1 << 30,
                                           .max_shader_storage_block_size = 1LL << 40,
                                           .max_texture_size = 1 << 30,
                                           .max_fragment_uniform_blocks = 1 << 30,
                                           .max_fragment_storage_blocks = 1 << 30};

Sweep expand_sweep(const Catalogue& catalogue, const GlLimits& limits, const SweepOptions& options);

// The group's baseline: the member whose variant says `baseline = true`, else the first id.
std::string baseline_of(const std::vector<const SweepCase*>& group);

}  // namespace litbench
