#include "program/instruction_mix.hpp"

#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <fmt/core.h>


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

ProgramMix program_mix(const OfflineCompiler& compiler, const ProgramSources& sources) {
    const SpirvText spirv = compiler.compile(sources);
    return {count_instruction_mix(spirv.vertex), count_instruction_mix(spirv.fragment)};
}

ProgramMix InstructionMixes::of(const ProgramSources& sources) {
    const std::string key = sources.vertex.text + '\x1f' + sources.fragment.text;
    auto it = counted_.find(key);
    if (it == counted_.end()) it = counted_.emplace(key, program_mix(compiler_, sources)).first;
    return it->second;
}

}  // namespace litbench
