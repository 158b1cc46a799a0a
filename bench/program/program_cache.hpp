#pragma once
// Programs compiled once per distinct assembled source: a sweep draws the same
// variant at many sizes and tessellations, and compiling is the largest cost
// after drawing on a software rasteriser. With a folder, linked programs are
// also kept on disk (GL_ARB_get_program_binary), keyed by the sources and the
// driver string, so a second run skips compilation altogether.
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "program/program.hpp"

namespace litbench {

// Whether a stored binary's format is among GL_PROGRAM_BINARY_FORMATS.
bool binary_format_offered(GLenum format, const std::vector<GLenum>& offered);
// GL_PROGRAM_BINARY_FORMATS of the current context.
std::vector<GLenum> offered_binary_formats();

class ProgramCache {
public:
    ProgramCache() = default;
    // `driver`: GL_RENDERER and GL_VERSION; a binary only loads into the driver that wrote it.
    ProgramCache(std::filesystem::path folder, std::string driver);

    std::shared_ptr<const ShaderProgram> get(const ProgramSources& sources);
    std::size_t compiled() const { return compiled_; }
    std::size_t reused() const { return reused_; }
    std::size_t loaded() const { return loaded_; }  // from disk

private:
    std::shared_ptr<const ShaderProgram> load(const std::string& key) const;
    void store(const std::string& key, const ShaderProgram& program) const;

    std::filesystem::path folder_;
    std::string driver_;
    std::map<std::string, std::shared_ptr<const ShaderProgram>> programs_;
    std::size_t compiled_ = 0, reused_ = 0, loaded_ = 0;
};

}  // namespace litbench
