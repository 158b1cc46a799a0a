#pragma once
// A program's assembled GLSL compiled offline, in this process: glslang to
// SPIR-V under OpenGL semantics, SPIRV-Tools' performance passes (those of
// `spirv-opt -O`), then disassembled as `spirv-dis` prints it. The same for
// every driver, so it shows what differs between two variants' math.
#include <string>

#include "program/program.hpp"

namespace litbench {

struct SpirvText {
    std::string vertex, fragment;  // optimised, disassembled
};

// glslang's tables of built-in symbols, made once per process and kept while
// an OfflineCompiler exists: building them was most of what a
// glslangValidator call cost (0.12 s of each). Not for use by two threads at once.
class OfflineCompiler {
public:
    OfflineCompiler();
    ~OfflineCompiler();
    OfflineCompiler(const OfflineCompiler&) = delete;
    OfflineCompiler& operator=(const OfflineCompiler&) = delete;

    // As `glslangValidator -G --target-env opengl --auto-map-locations
    // --auto-map-bindings` of both stages (linked), then optimised and
    // disassembled. InputError with the compiler's log when a stage does not
    // compile or link.
    SpirvText compile(const ProgramSources& sources) const;
};

}  // namespace litbench
