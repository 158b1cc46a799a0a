#include "test_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <memory>

namespace litbench::testing {

GlContext& context() {
    static GlContext shared;
    return shared;
}

CommandResult run_litbench(const std::string& arguments, const std::string& environment) {
    // Each test process keeps its own history: another test's runs must not
    // become this one's earlier runs (a test's own --history or LITBENCH_HISTORY wins).
    static const std::string history = (temporary_folder("history") / "history.sqlite").string();
    return run_shell("LITBENCH_HISTORY=" + history + " " + environment + " " + std::string(LITBENCH_EXE) + " " + arguments);
}

CommandResult run_shell(const std::string& shell_command) {
    const std::string command = shell_command + " 2>&1";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
    std::string output;
    std::array<char, 4096> buffer{};
    while (std::size_t n = std::fread(buffer.data(), 1, buffer.size(), pipe.get())) output.append(buffer.data(), n);
    const int status = pclose(pipe.release());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, output};
}

namespace {

struct FolderCleanup {
    std::vector<std::filesystem::path> folders;
    ~FolderCleanup() {
        std::error_code ec;
        for (const auto& f : folders) std::filesystem::remove_all(f, ec);
    }
};

}  // namespace

std::filesystem::path temporary_folder(const std::string& name) {
    static FolderCleanup cleanup;
    const auto folder = std::filesystem::temp_directory_path() / ("litbench-test-" + name + "-" + std::to_string(::getpid()));
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    cleanup.folders.push_back(folder);
    return folder;
}

std::string read_text(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), {}};
}

bool all_finite(const Image& image) {
    for (float v : image.pixels)
        if (!std::isfinite(v)) return false;
    return true;
}

}  // namespace litbench::testing
