#include "draw/uniforms.hpp"

#include <fmt/core.h>
#include <glm/gtc/type_ptr.hpp>

#include "core/error.hpp"

namespace litbench {

void set_uniform(const ShaderProgram& program, const std::string& name, glm::vec4 value) {
    const UniformSlot& slot = program.uniform(name);
    if (slot.location < 0) return;
    const GLuint id = program.id();
    switch (slot.type) {
        case GL_FLOAT: glProgramUniform1f(id, slot.location, value.x); break;
        case GL_FLOAT_VEC2: glProgramUniform2fv(id, slot.location, 1, glm::value_ptr(value)); break;
        case GL_FLOAT_VEC3: glProgramUniform3fv(id, slot.location, 1, glm::value_ptr(value)); break;
        case GL_FLOAT_VEC4: glProgramUniform4fv(id, slot.location, 1, glm::value_ptr(value)); break;
        case GL_INT: glProgramUniform1i(id, slot.location, static_cast<GLint>(value.x)); break;
        case GL_UNSIGNED_INT: glProgramUniform1ui(id, slot.location, static_cast<GLuint>(value.x)); break;
        default: throw InputError(fmt::format("uniform '{}' has GL type 0x{:x}; litbench sets float, vecN and int", name, slot.type));
    }
}

void set_uniform(const ShaderProgram& program, const std::string& name, const glm::mat4& value) {
    const UniformSlot& slot = program.uniform(name);
    if (slot.location >= 0) glProgramUniformMatrix4fv(program.id(), slot.location, 1, GL_FALSE, glm::value_ptr(value));
}

void set_uniform(const ShaderProgram& program, const std::string& name, const glm::mat3& value) {
    const UniformSlot& slot = program.uniform(name);
    if (slot.location >= 0) glProgramUniformMatrix3fv(program.id(), slot.location, 1, GL_FALSE, glm::value_ptr(value));
}

void set_mesh_uniforms(const ShaderProgram& program, const PlacedMesh& mesh) {
    set_uniform(program, "ModelViewMatrix", mesh.model_view);
    set_uniform(program, "NormalMatrix", mesh.normal_matrix);
    set_uniform(program, "MVP", mesh.mvp);
    set_uniform(program, "ModelMatrix", mesh.model);
    set_uniform(program, "WorldNormalMatrix", mesh.world_normal_matrix);
    set_uniform(program, "Material.Ka", glm::vec4(mesh.material.ka, 0));
    set_uniform(program, "Material.Kd", glm::vec4(mesh.material.kd, 0));
    set_uniform(program, "Material.Ks", glm::vec4(mesh.material.ks, 0));
    set_uniform(program, "Material.Shininess", glm::vec4(mesh.material.shininess));
}

}  // namespace litbench
