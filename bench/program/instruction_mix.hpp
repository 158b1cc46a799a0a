#pragma once
// The static instruction mix of a program: its assembled GLSL compiled
// offline to optimised SPIR-V (offline_compile.hpp), then counted per class.
// The driver compiles to something else, but the optimised SPIR-V is the
// same for every driver, so it tells what differs between two variants' math.
#include <cstdint>
#include <map>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "program/offline_compile.hpp"
#include "program/program.hpp"

namespace litbench {

struct InstructionMix {
    int arithmetic = 0;      // float and integer arithmetic, comparisons, selects, conversions, cheap GLSL.std.450 functions
    int transcendental = 0;  // pow, exp, log, sqrt, inversesqrt, trigonometry, and normalize/length/distance (a square root each)
    int branches = 0;        // conditional branches and switches
    int loops = 0;           // loop headers left after optimisation
    // Loads by the memory they read, which drivers serve differently: uniform
    // loads (default-block uniforms, UBOs, push constants) from constant
    // buffers, storage loads (SSBOs) through the memory path with bounds checks.
    int uniform_loads = 0;
    int storage_loads = 0;
    int instructions = 0;    // every instruction in the function bodies

    bool operator==(const InstructionMix&) const = default;
};

struct ProgramMix {
    InstructionMix vertex, fragment;
    bool operator==(const ProgramMix&) const = default;
};

// The one name table of the counts, for every file that writes or reads them.
struct MixField {
    const char* key;
    int InstructionMix::*member;
};
extern const MixField instruction_mix_fields[7];
nlohmann::json to_json(const ProgramMix& mix);  // {"vertex": {...}, "fragment": {...}}

// The counts of one module's disassembly, as spirv-dis prints it.
InstructionMix count_instruction_mix(std::string_view disassembly);

// Each distinct program compiled offline once: a sweep shares programs across scenes.
class InstructionMixes {
public:
    // InputError with the compiler's log when a stage does not compile offline.
    ProgramMix of(const ProgramSources& sources);
    // A hash of the fragment stage's optimised SPIR-V, the code its mix
    // counts: equal where two sources compile to the same code, e.g. where
    // a #define differs that the code never reads.
    std::uint64_t fragment_code(const ProgramSources& sources);

private:
    struct Compiled {
        ProgramMix mix;
        std::uint64_t fragment_code = 0;
    };
    const Compiled& compiled(const ProgramSources& sources);

    OfflineCompiler compiler_;
    std::map<std::string, Compiled> compiled_;  // by vertex and fragment text
};

}  // namespace litbench
