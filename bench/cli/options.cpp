#include <ctime>

#include <fmt/chrono.h>
#include <fmt/core.h>

#include "cli/commands.hpp"
#include "core/build_info.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"

namespace litbench::cli {

Catalogue load_catalogue(const CommonOptions& common) {
    std::vector<std::filesystem::path> extra(common.variant_dirs.begin(), common.variant_dirs.end());
    return litbench::load_catalogue(data_paths(common.data_root), extra);
}

nlohmann::json device_context(const GlInfo& info) {
    nlohmann::json context = build_context();
    context.update({{"date", fmt::format("{:%Y-%m-%dT%H:%M:%S}", fmt::localtime(std::time(nullptr)))},
                    {"gl_vendor", info.vendor},
                    {"gl_renderer", info.renderer},
                    {"gl_version", info.version},
                    {"glsl_version", info.glsl_version},
                    {"driver", info.version},
                    {"egl_platform", info.platform},
                    {"egl_device", info.device_name}});
    return context;
}

std::pair<int, int> parse_size(const std::string& text) {
    const auto size = litbench::parse_size(text);
    if (!size) throw InputError(fmt::format("--size '{}': expected WIDTHxHEIGHT, e.g. 800x600", text));
    if (size->first <= 0 || size->second <= 0) throw InputError(fmt::format("--size '{}': width and height must be positive", text));
    return *size;
}

std::pair<std::string, std::string> parse_assignment(const std::string& text) {
    const auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0 || eq + 1 == text.size())
        throw InputError(fmt::format("--set '{}': expected key=value, e.g. lights=8", text));
    return {text.substr(0, eq), text.substr(eq + 1)};
}

}  // namespace litbench::cli
