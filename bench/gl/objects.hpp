#pragma once
// Move-only owners for GL names. An empty object (id 0) owns nothing; every
// owner deletes its name exactly once, on the context that is current.
#include <utility>

#include <epoxy/gl.h>

namespace litbench {

template <void (*Delete)(GLuint)>
class GlObject {
public:
    GlObject() = default;
    explicit GlObject(GLuint id) : id_(id) {}
    ~GlObject() { reset(); }
    GlObject(const GlObject&) = delete;
    GlObject& operator=(const GlObject&) = delete;
    GlObject(GlObject&& other) noexcept : id_(std::exchange(other.id_, 0)) {}
    GlObject& operator=(GlObject&& other) noexcept {
        if (this != &other) {
            reset();
            id_ = std::exchange(other.id_, 0);
        }
        return *this;
    }

    GLuint id() const { return id_; }
    explicit operator bool() const { return id_ != 0; }

private:
    void reset() {
        if (id_ != 0) Delete(id_);
        id_ = 0;
    }
    GLuint id_ = 0;
};

namespace gl_delete {
inline void buffer(GLuint id) { glDeleteBuffers(1, &id); }
inline void vertex_array(GLuint id) { glDeleteVertexArrays(1, &id); }
inline void texture(GLuint id) { glDeleteTextures(1, &id); }
inline void renderbuffer(GLuint id) { glDeleteRenderbuffers(1, &id); }
inline void framebuffer(GLuint id) { glDeleteFramebuffers(1, &id); }
inline void query(GLuint id) { glDeleteQueries(1, &id); }
inline void shader(GLuint id) { glDeleteShader(id); }
inline void program(GLuint id) { glDeleteProgram(id); }
}  // namespace gl_delete

using GlBuffer = GlObject<gl_delete::buffer>;
using GlVertexArray = GlObject<gl_delete::vertex_array>;
using GlTexture = GlObject<gl_delete::texture>;
using GlRenderbuffer = GlObject<gl_delete::renderbuffer>;
using GlFramebuffer = GlObject<gl_delete::framebuffer>;
using GlQuery = GlObject<gl_delete::query>;
using GlShader = GlObject<gl_delete::shader>;
using GlProgram = GlObject<gl_delete::program>;


// Usage: auto vbo = generate<GlBuffer>(glGenBuffers);
template <class Object>
Object generate(void(GLAPIENTRY* gen)(GLsizei, GLuint*)) {
    GLuint id = 0;
    gen(1, &id);
    return Object(id);
}

}  // namespace litbench
