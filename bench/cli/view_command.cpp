#include "cli/commands.hpp"
#include "core/error.hpp"

namespace litbench::cli {

Command add_view(CLI::App& app, const CommonOptions&) {
    auto* sub = app.add_subcommand("view", "interactive viewer (not built yet)");
    return {sub, [] () -> int { throw InputError("view is not available yet"); }};
}

}  // namespace litbench::cli
