#include "program/program.hpp"

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

std::string info_log(GLuint object, bool is_program) {
    GLint length = 0;
    (is_program ? glGetProgramiv : glGetShaderiv)(object, GL_INFO_LOG_LENGTH, &length);
    std::string log(static_cast<std::size_t>(std::max(length, 1)), '\0');
    (is_program ? glGetProgramInfoLog : glGetShaderInfoLog)(object, length, nullptr, log.data());
    log.resize(log.find('\0') == std::string::npos ? log.size() : log.find('\0'));
    return log;
}

GlShader compile(GLenum stage, const AssembledSource& source) {
    GlShader shader(glCreateShader(stage));
    const char* text = source.text.c_str();
    glShaderSource(shader.id(), 1, &text, nullptr);
    glCompileShader(shader.id());
    GLint ok = GL_FALSE;
    glGetShaderiv(shader.id(), GL_COMPILE_STATUS, &ok);
    if (!ok) {
        const char* name = stage == GL_VERTEX_SHADER ? "vertex" : "fragment";
        throw InputError(fmt::format("{} shader {} does not compile:\n{}", name,
                                     source.files.empty() ? "?" : source.files.front().string(),
                                     source.map_log(info_log(shader.id(), false))));
    }
    return shader;
}

}  // namespace

ShaderProgram::ShaderProgram(const ProgramSources& sources) : program_(glCreateProgram()) {
    const GlShader vertex = compile(GL_VERTEX_SHADER, sources.vertex);
    const GlShader fragment = compile(GL_FRAGMENT_SHADER, sources.fragment);
    glAttachShader(program_.id(), vertex.id());
    glAttachShader(program_.id(), fragment.id());
    glProgramParameteri(program_.id(), GL_PROGRAM_BINARY_RETRIEVABLE_HINT, GL_TRUE);
    glLinkProgram(program_.id());
    glDetachShader(program_.id(), vertex.id());
    glDetachShader(program_.id(), fragment.id());
    GLint ok = GL_FALSE;
    glGetProgramiv(program_.id(), GL_LINK_STATUS, &ok);
    if (!ok)
        throw InputError(fmt::format("program ({} + {}) does not link:\n{}", sources.vertex.files.front().string(),
                                     sources.fragment.files.front().string(),
                                     sources.fragment.map_log(info_log(program_.id(), true))));
}

std::optional<ShaderProgram> ShaderProgram::from_binary(GLenum format, const std::vector<char>& binary) {
    GlProgram program(glCreateProgram());
    glProgramBinary(program.id(), format, binary.data(), static_cast<GLsizei>(binary.size()));
    GLint ok = GL_FALSE;
    glGetProgramiv(program.id(), GL_LINK_STATUS, &ok);
    if (!ok) return std::nullopt;
    return ShaderProgram(std::move(program));
}

ShaderProgram::Binary ShaderProgram::binary() const {
    Binary b;
    GLint length = 0;
    glGetProgramiv(program_.id(), GL_PROGRAM_BINARY_LENGTH, &length);
    b.bytes.resize(static_cast<std::size_t>(length));
    GLsizei written = 0;
    if (length > 0) glGetProgramBinary(program_.id(), length, &written, &b.format, b.bytes.data());
    b.bytes.resize(static_cast<std::size_t>(written));
    return b;
}

const UniformSlot& ShaderProgram::uniform(const std::string& name) const {
    if (const auto it = uniforms_.find(name); it != uniforms_.end()) return it->second;
    UniformSlot slot;
    const GLuint index = glGetProgramResourceIndex(program_.id(), GL_UNIFORM, name.c_str());
    if (index != GL_INVALID_INDEX) {
        const GLenum properties[] = {GL_LOCATION, GL_TYPE};
        GLint values[2] = {-1, 0};
        glGetProgramResourceiv(program_.id(), GL_UNIFORM, index, 2, properties, 2, nullptr, values);
        slot = {values[0], static_cast<GLenum>(values[1])};
    }
    return uniforms_.emplace(name, slot).first->second;
}

}  // namespace litbench
