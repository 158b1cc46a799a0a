#include <ctime>

#include <fmt/chrono.h>
#include <fmt/core.h>

#include "cli/commands.hpp"
#include "core/build_info.hpp"
#include "core/error.hpp"
#include "core/parse.hpp"
#include "draw/light_upload.hpp"

namespace litbench::cli {

Catalogue load_catalogue(const CommonOptions& common) {
    std::vector<std::filesystem::path> extra(common.variant_dirs.begin(), common.variant_dirs.end());
    return litbench::load_catalogue(data_paths(common.data_root), extra);
}

ContextOptions context_options(const CommonOptions& common) {
    ContextOptions options{.device = common.device};
    if (!common.max_memory.empty()) options.memory_budget_bytes = parse_bytes("--max-memory", common.max_memory);
    return options;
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
                    {"egl_device", info.device_name},
                    {"software_renderer", is_software_renderer(info.device_extensions, info.renderer)},
                    // array-max declares its light array from this: another driver compiles another shader.
                    {"light_array_vec4s", light_array_vec4s(info.limits)}});
    return context;
}

}  // namespace litbench::cli
