#include "program/program_cache.hpp"

#include <algorithm>
#include <fstream>

#include <fmt/core.h>

#include "core/atomic_file.hpp"
#include "core/hash.hpp"

namespace litbench {

ProgramCache::ProgramCache(std::filesystem::path folder, std::string driver)
    : folder_(std::move(folder)), driver_(std::move(driver)) {}

std::shared_ptr<const ShaderProgram> ProgramCache::get(const ProgramSources& sources) {
    const std::string key = sources.vertex.text + '\0' + sources.fragment.text;
    if (const auto it = programs_.find(key); it != programs_.end()) {
        ++reused_;
        return it->second;
    }
    const std::string disk_key = fmt::format("{:016x}", fnv1a_64(key + '\0' + driver_));
    std::shared_ptr<const ShaderProgram> program = folder_.empty() ? nullptr : load(disk_key);
    if (program) {
        ++loaded_;
    } else {
        program = std::make_shared<const ShaderProgram>(sources);
        ++compiled_;
        if (!folder_.empty()) store(disk_key, *program);
    }
    return programs_.emplace(key, std::move(program)).first->second;
}

bool binary_format_offered(GLenum format, const std::vector<GLenum>& offered) {
    return std::ranges::find(offered, format) != offered.end();
}

std::vector<GLenum> offered_binary_formats() {
    GLint count = 0;
    glGetIntegerv(GL_NUM_PROGRAM_BINARY_FORMATS, &count);
    std::vector<GLint> formats(static_cast<std::size_t>(std::max(count, 0)));
    if (!formats.empty()) glGetIntegerv(GL_PROGRAM_BINARY_FORMATS, formats.data());
    return {formats.begin(), formats.end()};
}

// File layout: the binary format (GLenum, 4 bytes) then the driver's bytes.
std::shared_ptr<const ShaderProgram> ProgramCache::load(const std::string& key) const {
    std::ifstream in(folder_ / (key + ".bin"), std::ios::binary);
    GLenum format = 0;
    if (!in.read(reinterpret_cast<char*>(&format), sizeof format)) return nullptr;
    // glProgramBinary raises GL_INVALID_ENUM (a DeviceError through the debug
    // callback) for a format the driver no longer offers, even with the same
    // renderer and version strings: such a binary is compiled again instead.
    if (!binary_format_offered(format, offered_binary_formats())) return nullptr;
    const std::vector<char> bytes(std::istreambuf_iterator<char>(in), {});
    auto program = ShaderProgram::from_binary(format, bytes);
    return program ? std::make_shared<const ShaderProgram>(std::move(*program)) : nullptr;
}

void ProgramCache::store(const std::string& key, const ShaderProgram& program) const {
    const ShaderProgram::Binary binary = program.binary();
    if (binary.bytes.empty()) return;  // the driver offers no binary: nothing to keep
    write_atomically(folder_ / (key + ".bin"), [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary, std::ios::binary);
        out.write(reinterpret_cast<const char*>(&binary.format), sizeof binary.format);
        out.write(binary.bytes.data(), static_cast<std::streamsize>(binary.bytes.size()));
    });
}

}  // namespace litbench
