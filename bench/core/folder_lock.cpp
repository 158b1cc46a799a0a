#include "core/folder_lock.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/file.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <string_view>
#include <utility>

#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench {

std::optional<FileLock> FileLock::acquire(const std::filesystem::path& file, bool wait) {
    // A device's lock lives in the shared temporary folder, and another user's
    // run must be able to take it after this one: the file is left writable
    // by all (a lock holds no data). One made read-only by an older litbench
    // still locks: flock needs no write access; only the holder's pid is lost.
    int fd = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0666);
    const bool writable = fd >= 0;
    if (!writable && errno == EACCES) fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) throw InputError(fmt::format("{}: cannot open lock file: {}", file.string(), std::strerror(errno)));
    if (writable) ::fchmod(fd, 0666);  // past the umask; fails harmlessly on another user's file
    FileLock lock(fd);
    int taken = 0;
    do taken = ::flock(fd, LOCK_EX | (wait ? 0 : LOCK_NB));
    while (taken != 0 && errno == EINTR);
    if (taken != 0) {
        if (errno == EWOULDBLOCK) return std::nullopt;
        throw InputError(fmt::format("{}: cannot lock: {}", file.string(), std::strerror(errno)));
    }
    // Who holds it, for the next run's message.
    const std::string pid = std::to_string(::getpid()) + "\n";
    if (!writable) return lock;
    if (::ftruncate(fd, 0) != 0 || ::pwrite(fd, pid.data(), pid.size(), 0) != static_cast<ssize_t>(pid.size()))
        throw InputError(fmt::format("{}: cannot write lock file: {}", file.string(), std::strerror(errno)));
    return lock;
}

long FileLock::holder(const std::filesystem::path& file) {
    std::ifstream in(file);
    long pid = 0;
    return in >> pid ? pid : 0;
}

FileLock::FileLock(FileLock&& other) noexcept : fd_(std::exchange(other.fd_, -1)) {}

FileLock& FileLock::operator=(FileLock&& other) noexcept {
    if (this != &other) {
        if (fd_ >= 0) ::close(fd_);
        fd_ = std::exchange(other.fd_, -1);
    }
    return *this;
}

// Closing the last descriptor releases the flock.
FileLock::~FileLock() {
    if (fd_ >= 0) ::close(fd_);
}

namespace {

std::string pid_text(long pid) { return pid > 0 ? fmt::format("pid {}", pid) : "pid unknown"; }

FileLock lock_or_explain(const std::filesystem::path& file, bool wait, std::string_view what) {
    if (auto lock = FileLock::acquire(file, false)) return std::move(*lock);
    const std::string other = fmt::format("another litbench run ({}) is {}", pid_text(FileLock::holder(file)), what);
    if (!wait) throw InputError(fmt::format("{}; wait for it to finish, or pass --wait (lock: {})", other, file.string()));
    fmt::print(stderr, "{}; waiting for it\n", other);
    return std::move(*FileLock::acquire(file, true));
}

// File-name safe: the device's name can be anything.
std::string slug(const std::string& text) {
    std::string out;
    for (const char c : text.substr(0, 200)) out += std::isalnum(static_cast<unsigned char>(c)) ? c : '-';
    return out;
}

}  // namespace

FileLock lock_results_folder(const std::filesystem::path& folder, bool wait) {
    std::error_code ec;
    std::filesystem::create_directories(folder, ec);
    if (ec) throw InputError(fmt::format("{}: cannot create folder: {}", folder.string(), ec.message()));
    return lock_or_explain(folder / results_lock_file, wait, fmt::format("writing results into {}", folder.string()));
}

FileLock lock_device(const std::string& device) {
    const auto file = std::filesystem::temp_directory_path() / fmt::format("litbench-device-{}.lock", slug(device));
    return lock_or_explain(file, true, fmt::format("measuring on {}, and two runs at once spoil each other's timings", device));
}

}  // namespace litbench
