#pragma once
// A linked GL program built from assembled sources, with uniform locations
// looked up once. Compile and link failures are InputErrors whose text points
// at the original GLSL files.
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "gl/objects.hpp"
#include "program/source.hpp"

namespace litbench {

struct ProgramSources {
    AssembledSource vertex;
    AssembledSource fragment;
};

struct UniformSlot {
    GLint location = -1;  // -1: absent or optimised away, setting it is a no-op
    GLenum type = 0;
};

class ShaderProgram {
public:
    explicit ShaderProgram(const ProgramSources& sources);
    // A program the driver stored with binary(); empty when the driver refuses
    // it (another driver version), so the caller compiles instead.
    static std::optional<ShaderProgram> from_binary(GLenum format, const std::vector<char>& binary);

    struct Binary {
        GLenum format = 0;
        std::vector<char> bytes;
    };
    Binary binary() const;

    GLuint id() const { return program_.id(); }
    const UniformSlot& uniform(const std::string& name) const;

    // Programs are shared between cases with identical sources; whoever set the
    // per-scene uniforms last is recorded, so the next user knows to set its own.
    const void* constants_owner() const { return constants_owner_; }
    void set_constants_owner(const void* owner) const { constants_owner_ = owner; }

private:
    explicit ShaderProgram(GlProgram program) : program_(std::move(program)) {}

    mutable const void* constants_owner_ = nullptr;
    GlProgram program_;
    mutable std::unordered_map<std::string, UniformSlot> uniforms_;
};

}  // namespace litbench
