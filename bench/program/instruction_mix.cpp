#include "program/instruction_mix.hpp"

#include <fstream>
#include <future>
#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <fmt/core.h>

#include "core/child_process.hpp"
#include "core/error.hpp"

namespace litbench {
namespace {

// The SPIR-V opcodes and GLSL.std.450 instructions of each class; anything
// else (moves, composites, access chains, stores) counts only as an instruction.
const std::set<std::string_view> arithmetic_ops = {
    "OpFAdd", "OpFSub", "OpFMul", "OpFDiv", "OpFMod", "OpFRem", "OpFNegate", "OpIAdd", "OpISub", "OpIMul", "OpSDiv", "OpUDiv",
    "OpSMod", "OpUMod", "OpSRem", "OpSNegate", "OpDot", "OpVectorTimesScalar", "OpMatrixTimesScalar", "OpVectorTimesMatrix",
    "OpMatrixTimesVector", "OpMatrixTimesMatrix", "OpOuterProduct", "OpSelect", "OpConvertFToS", "OpConvertFToU", "OpConvertSToF",
    "OpConvertUToF", "OpFOrdEqual", "OpFOrdNotEqual", "OpFOrdLessThan", "OpFOrdGreaterThan", "OpFOrdLessThanEqual",
    "OpFOrdGreaterThanEqual", "OpFUnordEqual", "OpFUnordNotEqual", "OpFUnordLessThan", "OpFUnordGreaterThan",
    "OpFUnordLessThanEqual", "OpFUnordGreaterThanEqual", "OpIEqual", "OpINotEqual", "OpSLessThan", "OpSGreaterThan",
    "OpSLessThanEqual", "OpSGreaterThanEqual", "OpULessThan", "OpUGreaterThan", "OpULessThanEqual", "OpUGreaterThanEqual",
    "OpLogicalAnd", "OpLogicalOr", "OpLogicalNot", "OpLogicalEqual", "OpLogicalNotEqual", "OpIsNan", "OpIsInf",
    "OpShiftLeftLogical", "OpShiftRightLogical", "OpShiftRightArithmetic", "OpBitwiseAnd", "OpBitwiseOr", "OpBitwiseXor", "OpNot"};
const std::set<std::string_view> transcendental_functions = {
    "Pow", "Exp", "Exp2", "Log", "Log2", "Sqrt", "InverseSqrt", "Sin", "Cos", "Tan", "Asin", "Acos", "Atan", "Atan2",
    "Sinh", "Cosh", "Tanh", "Asinh", "Acosh", "Atanh", "Normalize", "Length", "Distance", "Refract"};
const std::set<std::string_view> branch_ops = {"OpBranchConditional", "OpSwitch"};
const std::set<std::string_view> uniform_classes = {"Uniform", "UniformConstant", "StorageBuffer", "PushConstant"};

std::vector<std::string> words_of(const std::string& line) {
    std::istringstream in(line);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    return words;
}

// One disassembled instruction: "%id = OpName %type operands..." or "OpName operands...".
struct Instruction {
    std::string result, op;
    std::vector<std::string> operands;
};

std::optional<Instruction> parse(const std::string& line) {
    std::vector<std::string> w = words_of(line);
    if (w.empty() || w.front().starts_with(';')) return std::nullopt;
    Instruction i;
    std::size_t at = 0;
    if (w.size() >= 3 && w[1] == "=") i.result = w[0], at = 2;
    i.op = w[at];
    i.operands.assign(w.begin() + static_cast<std::ptrdiff_t>(at) + 1, w.end());
    return i;
}

}  // namespace

const MixField instruction_mix_fields[6] = {
    {"arithmetic", &InstructionMix::arithmetic}, {"transcendental", &InstructionMix::transcendental},
    {"branches", &InstructionMix::branches},     {"loops", &InstructionMix::loops},
    {"uniform_loads", &InstructionMix::uniform_loads}, {"instructions", &InstructionMix::instructions},
};

nlohmann::json to_json(const ProgramMix& mix) {
    nlohmann::json j;
    for (const auto& [stage, counts] : {std::pair{"vertex", &mix.vertex}, {"fragment", &mix.fragment}})
        for (const MixField& f : instruction_mix_fields) j[stage][f.key] = counts->*f.member;
    return j;
}

InstructionMix count_instruction_mix(std::string_view disassembly) {
    InstructionMix mix;
    std::map<std::string, std::string> pointer_class;  // pointer type id -> storage class
    std::map<std::string, std::string> type_of;        // result id -> its type id
    bool in_function = false;
    std::istringstream in{std::string(disassembly)};
    for (std::string line; std::getline(in, line);) {
        const auto parsed = parse(line);
        if (!parsed) continue;
        const Instruction& i = *parsed;
        if (i.op == "OpTypePointer" && !i.operands.empty()) pointer_class[i.result] = i.operands[0];
        if (!i.result.empty() && !i.operands.empty()) type_of[i.result] = i.operands[0];
        if (i.op == "OpFunction") in_function = true;
        if (!in_function || i.op == "OpLabel" || i.op == "OpFunction" || i.op == "OpFunctionEnd") continue;
        ++mix.instructions;
        if (arithmetic_ops.contains(i.op)) ++mix.arithmetic;
        if (branch_ops.contains(i.op)) ++mix.branches;
        if (i.op == "OpLoopMerge") ++mix.loops;
        if (i.op == "OpExtInst" && i.operands.size() >= 3)
            ++(transcendental_functions.contains(i.operands[2]) ? mix.transcendental : mix.arithmetic);
        if (i.op == "OpLoad" && i.operands.size() >= 2) {
            const auto type = type_of.find(i.operands[1]);
            const auto storage = type == type_of.end() ? pointer_class.end() : pointer_class.find(type->second);
            if (storage != pointer_class.end() && uniform_classes.contains(storage->second)) ++mix.uniform_loads;
        }
    }
    return mix;
}

OfflineTools OfflineTools::found_at_build() {
    return {.glslang = LITBENCH_GLSLANG_VALIDATOR, .spirv_opt = LITBENCH_SPIRV_OPT, .spirv_dis = LITBENCH_SPIRV_DIS};
}

std::optional<std::string> OfflineTools::unavailable() const {
    std::vector<std::string> missing;
    for (const auto& [path, name, package] : {std::tuple{&glslang, "glslangValidator", "glslang-tools"},
                                              {&spirv_opt, "spirv-opt", "spirv-tools"}, {&spirv_dis, "spirv-dis", "spirv-tools"}})
        if (path->empty() || !std::filesystem::is_regular_file(*path))
            missing.push_back(fmt::format("{} (Debian package {})", name, package));
    if (missing.empty()) return std::nullopt;
    std::string why = "no static instruction mix: not found when litbench was configured: ";
    for (std::size_t i = 0; i < missing.size(); ++i) why += (i ? ", " : "") + missing[i];
    return why + "; install it and configure again";
}

namespace {

std::string read_file(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

void run_tool(const std::filesystem::path& tool, const std::vector<std::string>& arguments, const std::filesystem::path& folder,
              const std::string& log_name, const std::string& what) {
    const std::filesystem::path log = folder / log_name;
    if (run_program(tool, arguments, log, folder) != 0)
        throw InputError(fmt::format("{} failed on {}:\n{}", tool.filename().string(), what, read_file(log)));
}

std::string first_file(const AssembledSource& source) { return source.files.empty() ? "?" : source.files[0].string(); }

// Both stages in one glslangValidator: most of its 0.12 s a call is starting
// up and building its built-in symbol tables, not compiling (half the static
// mix's time in a run). Named by their extensions, it writes vert.spv and
// frag.spv into the folder it runs in.
void compile_offline(const OfflineTools& tools, const ProgramSources& sources, const std::filesystem::path& folder) {
    std::ofstream(folder / "program.vert", std::ios::binary) << sources.vertex.text;
    std::ofstream(folder / "program.frag", std::ios::binary) << sources.fragment.text;
    const std::string what = fmt::format("the program assembled from {} and {}", first_file(sources.vertex), first_file(sources.fragment));
    // OpenGL semantics (default-block uniforms allowed), locations and bindings filled in as a driver would.
    run_tool(tools.glslang, {"-G", "--target-env", "opengl", "--auto-map-locations", "--auto-map-bindings", "program.vert", "program.frag"},
             folder, "glslang.log", what);
}

InstructionMix stage_mix(const OfflineTools& tools, const AssembledSource& source, const std::string& stage,
                         const std::filesystem::path& folder) {
    const std::string what = fmt::format("the {} stage assembled from {}", stage, first_file(source));
    run_tool(tools.spirv_opt, {"-O", stage + ".spv", "-o", stage + ".opt.spv"}, folder, stage + ".log", what);
    run_tool(tools.spirv_dis, {"--no-color", stage + ".opt.spv", "-o", stage + ".dis"}, folder, stage + ".log", what);
    return count_instruction_mix(read_file(folder / (stage + ".dis")));
}

}  // namespace

ProgramMix program_mix(const OfflineTools& tools, const ProgramSources& sources) {
    if (const auto why = tools.unavailable()) throw std::runtime_error(*why);
    const TemporaryFolder folder("litbench-spirv");
    compile_offline(tools, sources, folder.path());
    // The two stages' optimiser and disassembler run side by side: most of their time is starting up.
    auto vertex = std::async(std::launch::async, [&] { return stage_mix(tools, sources.vertex, "vert", folder.path()); });
    const InstructionMix fragment = stage_mix(tools, sources.fragment, "frag", folder.path());
    return {vertex.get(), fragment};
}

}  // namespace litbench

namespace litbench {

std::optional<ProgramMix> InstructionMixes::of(const ProgramSources& sources) {
    if (tools_.unavailable()) return std::nullopt;
    const std::string key = sources.vertex.text + '\x1f' + sources.fragment.text;
    auto it = counted_.find(key);
    if (it == counted_.end()) it = counted_.emplace(key, program_mix(tools_, sources)).first;
    return it->second;
}

}  // namespace litbench
