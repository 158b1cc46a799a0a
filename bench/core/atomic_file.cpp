#include "core/atomic_file.hpp"

#include <unistd.h>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {

void write_atomically(const std::filesystem::path& file,
                      const std::function<void(const std::filesystem::path&)>& write) {
    namespace fs = std::filesystem;
    const fs::path folder = file.has_parent_path() ? file.parent_path() : fs::path(".");
    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec) throw InputError(fmt::format("{}: cannot create folder: {}", folder.string(), ec.message()));
    const fs::path temporary =
        folder / fmt::format(".{}.tmp-{}{}", file.stem().string(), ::getpid(), file.extension().string());
    try {
        write(temporary);
        fs::rename(temporary, file);
    } catch (...) {
        fs::remove(temporary, ec);
        throw;
    }
}

}  // namespace litbench
