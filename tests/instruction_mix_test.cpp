#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "draw/variant_mix.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

ProgramMix mix_of(const std::string& variant) {
    InstructionMixes mixes;
    return variant_mix(mixes, lt::catalogue(), lt::data(), lt::catalogue().variant(variant));
}

// The command-line tools' disassembly of a stage, as litbench made it before
// it compiled in-process: glslangValidator, `spirv-opt -O`, spirv-dis.
std::string disassembled_by_the_tools(const ProgramSources& sources, const std::string& stage) {
    const std::filesystem::path folder = lt::temporary_folder("spirv-tools-" + stage);
    std::ofstream(folder / "program.vert", std::ios::binary) << sources.vertex.text;
    std::ofstream(folder / "program.frag", std::ios::binary) << sources.fragment.text;
    const std::string in = "cd " + folder.string() + " && ";
    const lt::CommandResult compiled = lt::run_shell(
        in + "glslangValidator -G --target-env opengl --auto-map-locations --auto-map-bindings program.vert program.frag");
    EXPECT_EQ(compiled.exit_code, 0) << compiled.output;
    const lt::CommandResult optimised = lt::run_shell(in + "spirv-opt -O " + stage + ".spv -o opt.spv && spirv-dis --no-color opt.spv");
    EXPECT_EQ(optimised.exit_code, 0) << optimised.output;
    return optimised.output;
}

}  // namespace

TEST(InstructionMix, CountsEachClassOfADisassembly) {
    const InstructionMix mix = count_instruction_mix(R"(
               OpCapability Shader
          %1 = OpExtInstImport "GLSL.std.450"
      %float = OpTypeFloat 32
%_ptr_Uniform_float = OpTypePointer Uniform %float
%_ptr_Function_float = OpTypePointer Function %float
          %u = OpVariable %_ptr_Uniform_float Uniform
       %main = OpFunction %void None %3
          %5 = OpLabel
          %f = OpVariable %_ptr_Function_float Function
          %6 = OpLoad %float %u
          %7 = OpLoad %float %f
          %8 = OpFMul %float %6 %7
          %9 = OpExtInst %float %1 Acos %8
         %10 = OpExtInst %float %1 FMax %9 %8
               OpLoopMerge %11 %12 None
               OpBranchConditional %c %11 %12
               OpReturn
               OpFunctionEnd
)");
    EXPECT_EQ(mix.uniform_loads, 1);  // %u, not the function-local %f
    EXPECT_EQ(mix.arithmetic, 2);     // the multiply and FMax
    EXPECT_EQ(mix.transcendental, 1);
    EXPECT_EQ(mix.loops, 1);
    EXPECT_EQ(mix.branches, 1);
    EXPECT_EQ(mix.instructions, 9);  // labels and function brackets are no instructions
}

// OpenGL's SPIR-V 1.0 has no StorageBuffer class: a shader storage block is
// a Uniform variable of a struct decorated BufferBlock, read through access chains.
TEST(InstructionMix, LoadsFromAShaderStorageBlockAreStorageLoadsNotUniformLoads) {
    const InstructionMix mix = count_instruction_mix(R"(
               OpDecorate %Lights BufferBlock
               OpDecorate %Material Block
      %float = OpTypeFloat 32
     %Lights = OpTypeStruct %float
   %Material = OpTypeStruct %float
%_ptr_Uniform_Lights = OpTypePointer Uniform %Lights
%_ptr_Uniform_Material = OpTypePointer Uniform %Material
%_ptr_Uniform_float = OpTypePointer Uniform %float
        %int = OpTypeInt 32 1
      %int_0 = OpConstant %int 0
     %lights = OpVariable %_ptr_Uniform_Lights Uniform
   %material = OpVariable %_ptr_Uniform_Material Uniform
       %main = OpFunction %void None %3
          %5 = OpLabel
          %6 = OpAccessChain %_ptr_Uniform_float %lights %int_0
          %7 = OpLoad %float %6
          %8 = OpAccessChain %_ptr_Uniform_float %material %int_0
          %9 = OpLoad %float %8
         %10 = OpCopyObject %_ptr_Uniform_float %6
         %11 = OpLoad %float %10
               OpReturn
               OpFunctionEnd
)");
    EXPECT_EQ(mix.storage_loads, 2);  // through the access chain, and through a copy of it
    EXPECT_EQ(mix.uniform_loads, 1);  // the UBO's
}

// The shipped variants the lecture's storages give: the uniform array reads
// its lights as uniforms, the SSBO variant as storage, with the same math.
TEST(InstructionMix, TheSsboVariantReadsItsLightsAsStorageAndTheArrayAsUniforms) {
    const InstructionMix array = mix_of("multilight/array").fragment, ssbo = mix_of("multilight/ssbo").fragment;
    EXPECT_EQ(array.storage_loads, 0);
    EXPECT_GT(ssbo.storage_loads, 0);
    EXPECT_EQ(array.arithmetic, ssbo.arithmetic);
    EXPECT_EQ(array.transcendental, ssbo.transcendental);
}

// A light count compiled in (a #define sizing the loop) makes a code per
// count; a loop to a uniform count or to an SSBO's length is one code.
TEST(InstructionMix, ALightCountCompiledInIsACodePerCountAndAUniformCountIsOneCode) {
    InstructionMixes mixes;
    const auto in_code = [&](const std::string& variant) {
        return light_count_in_code(mixes, lt::catalogue(), lt::data(), lt::catalogue().variant(variant));
    };
    EXPECT_TRUE(in_code("multilight/array"));
    EXPECT_TRUE(in_code("multilight/ubo"));
    EXPECT_FALSE(in_code("multilight/array-max"));
    EXPECT_FALSE(in_code("multilight/ssbo"));
}

TEST(InstructionMix, AcosCostsOneTranscendentalMoreThanTheCosineTest) {
    const InstructionMix acos = mix_of("spot/acos").fragment, cosine = mix_of("spot/cos").fragment;
    EXPECT_EQ(acos.transcendental, cosine.transcendental + 1);
    EXPECT_EQ(acos.branches, cosine.branches);
}

TEST(InstructionMix, TheSpecialisedDirectionalShaderHasNoBranchOnW) {
    const InstructionMix branch = mix_of("directional/branch").fragment;
    const InstructionMix separate = mix_of("directional/separate-directional").fragment;
    // The lecture's if on w, and what optimising it leaves (4 against 2 with glslang 12 and spirv-tools 2023.1).
    EXPECT_GT(branch.branches, separate.branches);
    EXPECT_GT(branch.instructions, separate.instructions);
}

TEST(InstructionMix, SourcesThatDifferOnlyInCommentsAndLayoutCountTheSame) {
    const PreparedCase prepared = prepare_case(lt::catalogue(), lt::data(), gl43_minimum_limits, {.variant = "spot/cos"});
    ProgramSources reworded = prepared.sources;
    for (AssembledSource* s : {&reworded.vertex, &reworded.fragment}) {
        const auto end_of_version = s->text.find('\n') + 1;
        s->text.insert(end_of_version, "// a comment and blank lines change no instruction\n\n\n");
    }
    ASSERT_NE(reworded.fragment.text, prepared.sources.fragment.text);
    InstructionMixes first, second;
    EXPECT_EQ(first.of(prepared.sources), second.of(reworded));
    EXPECT_GT(first.of(prepared.sources).fragment.instructions, 0);
}

// In-process compiling must count what the tools it replaced counted, on
// every shipped variant (their own scenes, light counts and defines).
TEST(InstructionMix, InProcessCountsEqualTheCommandLineToolsOnEveryVariant) {
    if (lt::run_shell("command -v glslangValidator && command -v spirv-opt && command -v spirv-dis").exit_code != 0)
        GTEST_SKIP() << "glslang-tools or spirv-tools not installed";
    InstructionMixes mixes;
    for (const VariantSpec& v : lt::catalogue().variants()) {
        const PreparedCase prepared =
            prepare_case(lt::catalogue(), lt::data(), gl43_minimum_limits, {.scene = v.scenes.front(), .variant = v.id});
        const ProgramMix in_process = mixes.of(prepared.sources);
        EXPECT_EQ(in_process.vertex, count_instruction_mix(disassembled_by_the_tools(prepared.sources, "vert"))) << v.id;
        EXPECT_EQ(in_process.fragment, count_instruction_mix(disassembled_by_the_tools(prepared.sources, "frag"))) << v.id;
    }
}

TEST(InstructionMix, ListJsonGivesEveryVariantOfAFamilyItsMix) {
    const auto result = lt::run_litbench("list --json --family spot");
    ASSERT_EQ(result.exit_code, 0) << result.output;
    const auto j = nlohmann::json::parse(result.output);
    ASSERT_FALSE(j["variants"].empty());
    for (const auto& v : j["variants"]) {
        ASSERT_TRUE(v["instruction_mix"].is_object()) << v["id"];
        EXPECT_GT(v["instruction_mix"]["fragment"]["instructions"].get<int>(), 0) << v["id"];
        EXPECT_GT(v["instruction_mix"]["fragment"]["transcendental"].get<int>(), 0) << v["id"];
    }
}

// A stage that does not compile names the stage and the files it was
// assembled from, and carries the compiler's log.
TEST(InstructionMix, AStageThatDoesNotCompileOfflineNamesItsFilesAndTheLog) {
    const PreparedCase prepared = prepare_case(lt::catalogue(), lt::data(), gl43_minimum_limits, {.variant = "spot/cos"});
    ProgramSources broken = prepared.sources;
    broken.fragment.text += "\nvoid not_glsl( {\n";
    try {
        InstructionMixes().of(broken);
        FAIL() << "a broken fragment stage compiled";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("glslang failed on the fragment stage assembled from"), std::string::npos) << message;
        EXPECT_NE(message.find(prepared.sources.fragment.files.at(0).filename().string()), std::string::npos) << message;
        EXPECT_NE(message.find("ERROR:"), std::string::npos) << "the compiler's log\n" << message;
    }
}
