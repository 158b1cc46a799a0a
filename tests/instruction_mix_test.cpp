#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "draw/variant_mix.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

namespace {

bool tools_installed() { return !OfflineTools::found_at_build().unavailable(); }

ProgramMix mix_of(const std::string& variant) {
    InstructionMixes mixes(OfflineTools::found_at_build());
    return *variant_mix(mixes, lt::catalogue(), lt::data(), lt::catalogue().variant(variant));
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

TEST(InstructionMix, AcosCostsOneTranscendentalMoreThanTheCosineTest) {
    if (!tools_installed()) GTEST_SKIP() << *OfflineTools::found_at_build().unavailable();
    const InstructionMix acos = mix_of("spot/acos").fragment, cosine = mix_of("spot/cos").fragment;
    EXPECT_EQ(acos.transcendental, cosine.transcendental + 1);
    EXPECT_EQ(acos.branches, cosine.branches);
}

TEST(InstructionMix, TheSpecialisedDirectionalShaderHasNoBranchOnW) {
    if (!tools_installed()) GTEST_SKIP() << *OfflineTools::found_at_build().unavailable();
    const InstructionMix branch = mix_of("directional/branch").fragment;
    const InstructionMix separate = mix_of("directional/separate-directional").fragment;
    // The lecture's if on w, and what optimising it leaves (4 against 2 with glslang 12 and spirv-tools 2023.1).
    EXPECT_GT(branch.branches, separate.branches);
    EXPECT_GT(branch.instructions, separate.instructions);
}

TEST(InstructionMix, SourcesThatDifferOnlyInCommentsAndLayoutCountTheSame) {
    if (!tools_installed()) GTEST_SKIP() << *OfflineTools::found_at_build().unavailable();
    const PreparedCase prepared = prepare_case(lt::catalogue(), lt::data(), gl43_minimum_limits, {.variant = "spot/cos"});
    ProgramSources reworded = prepared.sources;
    for (AssembledSource* s : {&reworded.vertex, &reworded.fragment}) {
        const auto end_of_version = s->text.find('\n') + 1;
        s->text.insert(end_of_version, "// a comment and blank lines change no instruction\n\n\n");
    }
    ASSERT_NE(reworded.fragment.text, prepared.sources.fragment.text);
    InstructionMixes first(OfflineTools::found_at_build()), second(OfflineTools::found_at_build());
    EXPECT_EQ(first.of(prepared.sources), second.of(reworded));
    EXPECT_GT(first.of(prepared.sources)->fragment.instructions, 0);
}

TEST(InstructionMix, MissingToolsAreNamedWithTheirPackage) {
    const OfflineTools none{};
    ASSERT_TRUE(none.unavailable());
    EXPECT_NE(none.unavailable()->find("spirv-opt (Debian package spirv-tools)"), std::string::npos) << *none.unavailable();
    EXPECT_NE(none.unavailable()->find("glslangValidator (Debian package glslang-tools)"), std::string::npos);
    InstructionMixes mixes(none);
    EXPECT_FALSE(variant_mix(mixes, lt::catalogue(), lt::data(), lt::catalogue().variant("spot/cos")));
}

TEST(InstructionMix, ListJsonGivesEveryVariantOfAFamilyItsMix) {
    if (!tools_installed()) GTEST_SKIP() << *OfflineTools::found_at_build().unavailable();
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

// One glslangValidator compiles both stages; a stage that does not compile
// still names the files it was assembled from and carries the compiler's log.
TEST(InstructionMix, AStageThatDoesNotCompileOfflineNamesItsFilesAndTheLog) {
    if (!tools_installed()) GTEST_SKIP() << *OfflineTools::found_at_build().unavailable();
    const PreparedCase prepared = prepare_case(lt::catalogue(), lt::data(), gl43_minimum_limits, {.variant = "spot/cos"});
    ProgramSources broken = prepared.sources;
    broken.fragment.text += "\nvoid not_glsl( {\n";
    try {
        program_mix(OfflineTools::found_at_build(), broken);
        FAIL() << "a broken fragment stage compiled";
    } catch (const InputError& e) {
        const std::string message = e.what();
        EXPECT_NE(message.find("glslangValidator failed on the program assembled from"), std::string::npos) << message;
        EXPECT_NE(message.find(prepared.sources.fragment.files.at(0).filename().string()), std::string::npos) << message;
        EXPECT_NE(message.find("program.frag"), std::string::npos) << "the compiler's log names the stage\n" << message;
    }
}
