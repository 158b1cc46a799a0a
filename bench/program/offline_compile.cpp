#include "program/offline_compile.hpp"

#include <array>
#include <memory>

#include <fmt/core.h>
#include <glslang/Public/ResourceLimits.h>
#include <glslang/Public/ShaderLang.h>
#include <glslang/SPIRV/GlslangToSpv.h>
#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include "core/error.hpp"

namespace litbench {
namespace {

// glslangValidator's -G: SPIR-V 1.0 for OpenGL 4.5, client input semantics 100.
constexpr int opengl_input_semantics = 100;
constexpr int default_version = 100;  // glslangValidator's when a source has no #version (ours all do)
const auto messages = static_cast<EShMessages>(EShMsgDefault | EShMsgSpvRules);
// spirv-opt's default environment, and spirv-dis's default output (indented, friendly names, with the header).
constexpr spv_target_env optimiser_environment = SPV_ENV_UNIVERSAL_1_6;
constexpr std::uint32_t disassembly_options = SPV_BINARY_TO_TEXT_OPTION_INDENT | SPV_BINARY_TO_TEXT_OPTION_FRIENDLY_NAMES;

std::string first_file(const AssembledSource& source) { return source.files.empty() ? "?" : source.files[0].string(); }

std::unique_ptr<glslang::TShader> parsed(EShLanguage stage, const AssembledSource& source) {
    auto shader = std::make_unique<glslang::TShader>(stage);
    const char* text = source.text.c_str();
    shader->setStrings(&text, 1);
    shader->setEnvInput(glslang::EShSourceGlsl, stage, glslang::EShClientOpenGL, opengl_input_semantics);
    shader->setEnvClient(glslang::EShClientOpenGL, glslang::EShTargetOpenGL_450);
    shader->setEnvTarget(glslang::EShTargetSpv, glslang::EShTargetSpv_1_0);
    // Locations and bindings filled in as a driver would.
    shader->setAutoMapLocations(true);
    shader->setAutoMapBindings(true);
    if (!shader->parse(GetDefaultResources(), default_version, false, messages))
        throw InputError(fmt::format("glslang failed on the {} stage assembled from {}:\n{}", stage == EShLangVertex ? "vertex" : "fragment",
                                     first_file(source), shader->getInfoLog()));
    return shader;
}

std::string optimised_disassembly(const std::vector<unsigned int>& spirv, const std::string& what) {
    std::string log;
    const auto collect = [&log](spv_message_level_t, const char*, const spv_position_t& at, const char* message) {
        log += fmt::format("{}: {}\n", at.index, message);
    };
    spvtools::Optimizer optimiser(optimiser_environment);
    optimiser.SetMessageConsumer(collect);
    optimiser.RegisterPerformancePasses();
    std::vector<std::uint32_t> optimised;
    if (!optimiser.Run(spirv.data(), spirv.size(), &optimised))
        throw InputError(fmt::format("SPIRV-Tools' optimiser failed on {}:\n{}", what, log));
    spvtools::SpirvTools tools(optimiser_environment);
    tools.SetMessageConsumer(collect);
    std::string text;
    if (!tools.Disassemble(optimised, &text, disassembly_options))
        throw InputError(fmt::format("SPIRV-Tools' disassembler failed on {}:\n{}", what, log));
    return text;
}

}  // namespace

OfflineCompiler::OfflineCompiler() { glslang::InitializeProcess(); }

OfflineCompiler::~OfflineCompiler() { glslang::FinalizeProcess(); }

SpirvText OfflineCompiler::compile(const ProgramSources& sources) const {
    // The shaders outlive the program that links them.
    const auto vertex = parsed(EShLangVertex, sources.vertex), fragment = parsed(EShLangFragment, sources.fragment);
    glslang::TProgram program;
    program.addShader(vertex.get());
    program.addShader(fragment.get());
    const std::string what = fmt::format("the program assembled from {} and {}", first_file(sources.vertex), first_file(sources.fragment));
    if (!program.link(messages) || !program.mapIO())
        throw InputError(fmt::format("glslang failed to link {}:\n{}", what, program.getInfoLog()));
    std::array<std::vector<unsigned int>, 2> spirv;
    glslang::GlslangToSpv(*program.getIntermediate(EShLangVertex), spirv[0]);
    glslang::GlslangToSpv(*program.getIntermediate(EShLangFragment), spirv[1]);
    return {optimised_disassembly(spirv[0], "the vertex stage of " + what), optimised_disassembly(spirv[1], "the fragment stage of " + what)};
}

}  // namespace litbench
