#pragma once
// Uniform writes that follow the type the GLSL declares (a lecture struct may
// hold Position as vec3 or vec4), and skip uniforms the program does not use.
#include <string>

#include <glm/mat3x3.hpp>
#include <glm/mat4x4.hpp>
#include <glm/vec4.hpp>

#include "program/program.hpp"
#include "scene/scene.hpp"

namespace litbench {

void set_uniform(const ShaderProgram& program, const std::string& name, glm::vec4 value);
void set_uniform(const ShaderProgram& program, const std::string& name, const glm::mat4& value);
void set_uniform(const ShaderProgram& program, const std::string& name, const glm::mat3& value);

// The cookbook's per-draw uniforms: ModelViewMatrix, NormalMatrix, MVP and Material.
void set_mesh_uniforms(const ShaderProgram& program, const PlacedMesh& mesh);

}  // namespace litbench
