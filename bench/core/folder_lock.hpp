#pragma once
// Two runs writing one results folder lose the first one's results; two runs
// measuring on one device spoil each other's timings. Each takes an exclusive
// advisory lock (flock) first. The kernel drops it when the process ends, by
// kill -9 too, so a crashed run never leaves a stale lock behind.
#include <filesystem>
#include <optional>
#include <string>

namespace litbench {

class FileLock {
public:
    // The lock on `file` (created if need be), or nothing when another process
    // holds it and `wait` is false; with `wait`, blocks until it is free.
    static std::optional<FileLock> acquire(const std::filesystem::path& file, bool wait);
    // The pid the current holder wrote into `file`; 0 when unknown.
    static long holder(const std::filesystem::path& file);

    FileLock(FileLock&& other) noexcept;
    FileLock& operator=(FileLock&& other) noexcept;
    FileLock(const FileLock&) = delete;
    FileLock& operator=(const FileLock&) = delete;
    ~FileLock();

private:
    explicit FileLock(int fd) : fd_(fd) {}
    int fd_ = -1;
};

// The lock file in a results folder. It stays after the run (the lock is the
// kernel's, on the open file), and it is no temporary.
inline constexpr const char* results_lock_file = ".litbench.lock";

// OUT/.litbench.lock. Held by another run: InputError naming its pid, or with
// `wait` a line on stderr and a wait for it.
FileLock lock_results_folder(const std::filesystem::path& folder, bool wait);

// One lock per device (`device` names it: renderer and EGL device), in the
// system temp folder. Held by another run: a line on stderr, then a wait, so
// that two measuring runs take turns instead of spoiling each other's timings.
FileLock lock_device(const std::string& device);

}  // namespace litbench
