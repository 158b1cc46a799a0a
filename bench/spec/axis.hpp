#pragma once
// The axes litbench itself knows how to vary. Any other axis name is a key of
// a variant's [params], an open set the variant file declares.
#include <optional>
#include <string_view>

#include "core/name_table.hpp"

namespace litbench {

enum class BuiltinAxis {
    lights,        // the light ring's count: an integer of at least 0
    size,          // the render target, "WIDTHxHEIGHT"
    tessellation,  // of the generated shapes: an integer of at least 1
};

inline constexpr NamedValue<BuiltinAxis> builtin_axis_names[] = {
    {BuiltinAxis::lights, "lights"}, {BuiltinAxis::size, "size"}, {BuiltinAxis::tessellation, "tessellation"}};

inline std::optional<BuiltinAxis> builtin_axis(std::string_view name) { return value_named(builtin_axis_names, name); }

}  // namespace litbench
