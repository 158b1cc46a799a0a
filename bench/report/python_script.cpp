#include "report/python_script.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

#include <fmt/core.h>

#include "core/error.hpp"

extern char** environ;

namespace litbench {

std::filesystem::path chart_script(const DataPaths& paths) { return paths.root / "bench" / "report" / "charts.py"; }

namespace {

int exit_code_of(pid_t child, const std::string& script) {
    int status = 0;
    while (waitpid(child, &status, 0) < 0)
        if (errno != EINTR) throw std::runtime_error(fmt::format("waiting for {}: {}", script, std::strerror(errno)));
    if (WIFEXITED(status)) return WEXITSTATUS(status);
    throw std::runtime_error(fmt::format("{} was killed by signal {}", script, WTERMSIG(status)));
}

}  // namespace

int run_python_script(const std::filesystem::path& script, const std::vector<std::string>& arguments) {
    if (!std::filesystem::is_regular_file(script))
        throw InputError(fmt::format("{}: chart script not found (is --data the litbench source tree?)", script.string()));
    // -B: the chart modules are imported from the source tree, which is the
    // user's clone (or read-only): no __pycache__ is written into it.
    std::vector<std::string> words = {python_interpreter, "-B", script.string()};
    words.insert(words.end(), arguments.begin(), arguments.end());
    std::vector<char*> argv;
    for (std::string& w : words) argv.push_back(w.data());
    argv.push_back(nullptr);
    // The child writes to the same stdout: what litbench printed so far must come out first.
    std::fflush(stdout);
    std::fflush(stderr);
    pid_t child = 0;
    if (const int error = posix_spawn(&child, python_interpreter, nullptr, nullptr, argv.data(), environ); error != 0)
        throw std::runtime_error(fmt::format("cannot start {}: {} (install python3 and python3-matplotlib)", python_interpreter,
                                             std::strerror(error)));
    return exit_code_of(child, script.string());
}

}  // namespace litbench
