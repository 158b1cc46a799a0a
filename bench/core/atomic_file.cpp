#include "core/atomic_file.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {
namespace {

// Without it a power cut after the rename can leave an empty file: the
// rename reaches the disk before the data does.
void sync_to_disk(const std::filesystem::path& path, int flags, const std::filesystem::path& named) {
    const int fd = ::open(path.c_str(), flags | O_CLOEXEC);
    const bool synced = fd >= 0 && ::fsync(fd) == 0;
    const int error = errno;
    if (fd >= 0) ::close(fd);
    if (!synced) throw InputError(fmt::format("{}: cannot sync to disk: {}", named.string(), std::strerror(error)));
}

}  // namespace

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
        sync_to_disk(temporary, O_RDONLY, file);
        fs::rename(temporary, file);
    } catch (...) {
        fs::remove(temporary, ec);
        throw;
    }
    // The rename itself is an entry in the folder.
    sync_to_disk(folder, O_RDONLY | O_DIRECTORY, folder);
}

}  // namespace litbench
