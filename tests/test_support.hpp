#pragma once
// Shared by the tests: the real data tree, one GL context per test process,
// and running the real `litbench` executable.
#include <filesystem>
#include <string>

#include "gl/context.hpp"
#include "image/image.hpp"
#include "shipped_data.hpp"

namespace litbench::testing {

GlContext& context();

struct CommandResult {
    int exit_code;
    std::string output;  // stdout and stderr together
};
// `environment` is prefixed to the command line ("NAME=value ...").
CommandResult run_litbench(const std::string& arguments, const std::string& environment = {});
// Any shell command line, stderr folded into stdout.
CommandResult run_shell(const std::string& command);

// A fresh, empty folder under the system temp folder, removed at exit.
std::filesystem::path temporary_folder(const std::string& name);

// A whole file as it is on disk; empty when it cannot be read.
std::string read_text(const std::filesystem::path& file);

bool all_finite(const Image& image);

}  // namespace litbench::testing

// Some tests pin one driver's exact behaviour (an error text, a limit, the
// pixels a trap hits, the precision of pow): each names the driver it expects
// and what it pins, and skips with that reason on any other.
#define LITBENCH_EXPECTS_DRIVER(renderer_word, what)                                                         \
    if (::litbench::testing::context().info().renderer.find(renderer_word) == std::string::npos)             \
    GTEST_SKIP() << "pins " renderer_word "'s " what "; this driver is " << ::litbench::testing::context().info().renderer
