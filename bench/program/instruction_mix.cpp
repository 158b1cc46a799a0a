#include "program/instruction_mix.hpp"

#include <map>
#include <set>
#include <sstream>
#include <vector>

#include <fmt/core.h>

#include "core/hash.hpp"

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
const std::set<std::string_view> uniform_classes = {"Uniform", "UniformConstant", "PushConstant"};
// Under SPIR-V 1.0 (OpenGL's), a shader storage block is a Uniform-class
// variable whose struct is decorated BufferBlock; later, a StorageBuffer one.
constexpr std::string_view storage_class = "StorageBuffer", storage_block = "BufferBlock";
const std::set<std::string_view> access_chain_ops = {"OpAccessChain", "OpInBoundsAccessChain", "OpPtrAccessChain",
                                                     "OpInBoundsPtrAccessChain", "OpCopyObject"};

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

const MixField instruction_mix_fields[7] = {
    {"arithmetic", &InstructionMix::arithmetic}, {"transcendental", &InstructionMix::transcendental},
    {"branches", &InstructionMix::branches},     {"loops", &InstructionMix::loops},
    {"uniform_loads", &InstructionMix::uniform_loads}, {"storage_loads", &InstructionMix::storage_loads},
    {"instructions", &InstructionMix::instructions},
};

nlohmann::json to_json(const ProgramMix& mix) {
    nlohmann::json j;
    for (const auto& [stage, counts] : {std::pair{"vertex", &mix.vertex}, {"fragment", &mix.fragment}})
        for (const MixField& f : instruction_mix_fields) j[stage][f.key] = counts->*f.member;
    return j;
}

namespace {

// What a module's declarations say about the memory a pointer reads.
struct PointerMemory {
    std::map<std::string, std::pair<std::string, std::string>> pointer_type;  // id -> storage class, pointee type
    std::map<std::string, std::string> type_of;                                // result id -> its type id
    std::map<std::string, std::string> root_of;                                // access chain -> the variable it indexes
    std::set<std::string> storage_blocks;                                      // struct ids decorated BufferBlock

    void declare(const Instruction& i) {
        if (i.op == "OpTypePointer" && i.operands.size() >= 2) pointer_type[i.result] = {i.operands[0], i.operands[1]};
        if (i.op == "OpDecorate" && i.operands.size() >= 2 && i.operands[1] == storage_block) storage_blocks.insert(i.operands[0]);
        if (!i.result.empty() && !i.operands.empty()) type_of[i.result] = i.operands[0];
        if (access_chain_ops.contains(i.op) && i.operands.size() >= 2) root_of[i.result] = root(i.operands[1]);
    }
    std::string root(const std::string& pointer) const {
        const auto it = root_of.find(pointer);
        return it == root_of.end() ? pointer : it->second;
    }
    // The storage class and pointee of `id`'s pointer type, if it has one.
    const std::pair<std::string, std::string>* pointer_of(const std::string& id) const {
        const auto type = type_of.find(id);
        const auto pointer = type == type_of.end() ? pointer_type.end() : pointer_type.find(type->second);
        return pointer == pointer_type.end() ? nullptr : &pointer->second;
    }
    void count_load(const std::string& pointer, InstructionMix& mix) const {
        const auto* variable = pointer_of(root(pointer));
        if (!variable) return;
        const auto& [storage, pointee] = *variable;
        if (storage == storage_class || (storage == "Uniform" && storage_blocks.contains(pointee))) ++mix.storage_loads;
        else if (uniform_classes.contains(storage)) ++mix.uniform_loads;
    }
};

}  // namespace

InstructionMix count_instruction_mix(std::string_view disassembly) {
    InstructionMix mix;
    PointerMemory memory;
    bool in_function = false;
    std::istringstream in{std::string(disassembly)};
    for (std::string line; std::getline(in, line);) {
        const auto parsed = parse(line);
        if (!parsed) continue;
        const Instruction& i = *parsed;
        memory.declare(i);
        if (i.op == "OpFunction") in_function = true;
        if (!in_function || i.op == "OpLabel" || i.op == "OpFunction" || i.op == "OpFunctionEnd") continue;
        ++mix.instructions;
        if (arithmetic_ops.contains(i.op)) ++mix.arithmetic;
        if (branch_ops.contains(i.op)) ++mix.branches;
        if (i.op == "OpLoopMerge") ++mix.loops;
        if (i.op == "OpExtInst" && i.operands.size() >= 3)
            ++(transcendental_functions.contains(i.operands[2]) ? mix.transcendental : mix.arithmetic);
        if (i.op == "OpLoad" && i.operands.size() >= 2) memory.count_load(i.operands[1], mix);
    }
    return mix;
}

const InstructionMixes::Compiled& InstructionMixes::compiled(const ProgramSources& sources) {
    const std::string key = sources.vertex.text + '\x1f' + sources.fragment.text;
    auto it = compiled_.find(key);
    if (it == compiled_.end()) {
        const SpirvText spirv = compiler_.compile(sources);
        const ProgramMix mix{count_instruction_mix(spirv.vertex), count_instruction_mix(spirv.fragment)};
        it = compiled_.emplace(key, Compiled{mix, fnv1a_64(spirv.fragment)}).first;
    }
    return it->second;
}

ProgramMix InstructionMixes::of(const ProgramSources& sources) { return compiled(sources).mix; }

std::uint64_t InstructionMixes::fragment_code(const ProgramSources& sources) { return compiled(sources).fragment_code; }

}  // namespace litbench
