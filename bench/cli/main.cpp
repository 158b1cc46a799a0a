// litbench: benchmark OpenGL lighting-shader variants. A thin layer over
// litbench_lib: parse, dispatch, and turn errors into messages and exit codes.
#include <cstdio>
#include <exception>

#include <fmt/core.h>

#include "cli/commands.hpp"
#include "core/error.hpp"

namespace {

// Exit codes: 0 success, 1 a check failed or the device failed, 2 usage or input error.
constexpr int exit_input_error = 2;
constexpr int exit_device_error = 1;

}  // namespace

int main(int argc, char** argv) {
    using namespace litbench;
    CLI::App app{"litbench: benchmark, compare and check OpenGL lighting-shader variants", "litbench"};
    app.require_subcommand(1);
    app.set_version_flag("--version", LITBENCH_VERSION);
    cli::CommonOptions common;
    app.add_option("--data", common.data_root, "folder holding shaders/ and variants/ (default: the source tree)")
        ->envname("LITBENCH_DATA");
    app.add_option("--variants", common.variant_dirs, "extra folder of variant .toml files (ids relative to it)");
    app.add_option("--device", common.device, "EGL device: index or name substring (see `litbench info`)");
    app.add_option("--max-memory", common.max_memory,
                   "refuse a case needing more memory than this, e.g. 4G (default: half the machine's, at most the GPU's)");

    const std::vector<cli::Command> commands = {cli::add_info(app, common), cli::add_render(app, common),
                                                cli::add_list(app, common),  cli::add_check(app, common),
                                                cli::add_diff(app, common),  cli::add_view(app, common),
                                                cli::add_run(app, common),   cli::add_compare(app, common),
                                                cli::add_merge(app, common), cli::add_chart(app, common),
                                                cli::add_stress(app, common), cli::add_export(app, common)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        return code == 0 ? 0 : exit_input_error;  // CLI11's own codes start at 100
    }
    try {
        for (const cli::Command& command : commands)
            if (command.parsed->parsed()) return command.run();
        return exit_input_error;
    } catch (const InputError& e) {
        fmt::print(stderr, "litbench: {}\n", e.what());
        return exit_input_error;
    } catch (const DeviceError& e) {
        fmt::print(stderr, "litbench: {}\n", e.what());
        return exit_device_error;
    } catch (const std::exception& e) {
        fmt::print(stderr, "litbench: {}\n", e.what());
        return exit_device_error;
    }
}
