#pragma once
// GLSL assembly: `#include "file"` of shared pieces, `#include "@slot"` filled
// by the variant (or `#include "@slot=default.glsl"`), and #defines injected
// right after #version. `#line` directives keep every line attributable to its
// original file, so driver logs map back to `file:line`.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "spec/shader_inputs.hpp"

namespace litbench {

struct AssembledSource {
    std::string text;
    std::vector<std::filesystem::path> files;  // GLSL source-string number -> file
    // `// litbench-reference: key=value ...` lines of the included pieces: the
    // formulas the float64 reference must evaluate for this program.
    std::map<std::string, std::string> reference_terms;

    // "shaders/x.glsl:12: <message>" for a driver log line "0:12(5): <message>"
    // (Mesa) or "0(12) : <message>" (NVIDIA); other lines pass through.
    std::string map_log(const std::string& driver_log) const;
};

AssembledSource assemble_source(const std::filesystem::path& shader_root, const std::string& file,
                                const SlotFiles& slots, const Defines& defines);

}  // namespace litbench
