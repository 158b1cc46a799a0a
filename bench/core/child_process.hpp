#pragma once
// Runs a program as a child with its arguments passed as they are (no shell
// in between), its stdout and stderr together into a file.
#include <filesystem>
#include <string>
#include <vector>

namespace litbench {

// The child's exit code; std::runtime_error when it cannot start or dies of
// a signal. It runs in `working_folder` when one is given (tools that name
// their outputs themselves write there), else in this process's.
int run_program(const std::filesystem::path& program, const std::vector<std::string>& arguments, const std::filesystem::path& log,
                const std::filesystem::path& working_folder = {});

// A fresh folder under the system's temporary one, removed with its contents on destruction.
class TemporaryFolder {
public:
    explicit TemporaryFolder(const std::string& prefix);
    ~TemporaryFolder();
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const std::filesystem::path& path() const { return path_; }

private:
    std::filesystem::path path_;
};

}  // namespace litbench
