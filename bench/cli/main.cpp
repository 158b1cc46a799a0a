// litbench: benchmark OpenGL lighting-shader variants. A thin layer over
// litbench_lib: parse, dispatch, and turn errors into messages and exit codes.
#include <cstdio>
#include <cstring>
#include <exception>
#include <sstream>

#include <fmt/format.h>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/heap.hpp"
#include "core/nearest.hpp"

namespace {

// Exit codes: 0 success, 1 a check failed or the device failed, 2 usage or input error.
constexpr int exit_input_error = 2;
constexpr int exit_device_error = 1;

// CLI11 names what it did not expect ("The following argument was not
// expected: --filtr"); each such word gets the nearest subcommand or option
// of the subcommand being parsed.
// Without a subcommand CLI11 names none ("A subcommand is required"): then
// each word of the command line is a candidate.
void print_typo_hints(CLI::App& app, const std::string& message, const std::vector<std::string>& arguments) {
    std::string unexpected;
    if (const auto at = message.find("not expected: "); at != std::string::npos) unexpected = message.substr(at + std::strlen("not expected: "));
    else if (message.find("subcommand is required") != std::string::npos) unexpected = fmt::format("{}", fmt::join(arguments, " "));
    else return;
    std::vector<std::string> subcommands, options;
    const auto add_options = [&](const CLI::App& a) {
        for (const CLI::Option* option : a.get_options())
            for (const std::string& name : option->get_lnames()) options.push_back("--" + name);
    };
    add_options(app);
    for (const CLI::App* sub : app.get_subcommands([](const CLI::App*) { return true; })) {
        subcommands.push_back(sub->get_name());
        if (sub->parsed()) add_options(*sub);
    }
    std::istringstream words(unexpected);
    for (std::string word; words >> word;) {
        const std::string typed = word.substr(0, word.find('='));
        const std::string hint = litbench::did_you_mean(typed, typed.starts_with("-") ? options : subcommands);
        if (!hint.empty()) fmt::print(stderr, "{}: {}\n", typed, hint.substr(2));
    }
}

}  // namespace

int main(int argc, char** argv) {
    using namespace litbench;
    keep_freed_memory_mapped();  // before any GL: every frame litbench times is drawn on a settled heap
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
                                                cli::add_stress(app, common), cli::add_export(app, common),
                                                cli::add_history(app, common)};
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        const int code = app.exit(e);
        print_typo_hints(app, e.what(), std::vector<std::string>(argv + 1, argv + argc));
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
