#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "cli/commands.hpp"
#include "gl/context.hpp"

namespace litbench::cli {
namespace {

nlohmann::json to_json(const std::vector<EglDevice>& devices, const GlInfo& info) {
    nlohmann::json j;
    for (const auto& d : devices)
        j["devices"].push_back({{"index", d.index}, {"name", d.name}, {"renderer", d.renderer}, {"extensions", d.extensions}});
    if (devices.empty()) j["devices"] = nlohmann::json::array();
    const GlLimits& l = info.limits;
    j["chosen"] = {{"platform", info.platform},
                   {"device_index", info.device_index},
                   {"device_name", info.device_name},
                   {"vendor", info.vendor},
                   {"renderer", info.renderer},
                   {"version", info.version},
                   {"glsl_version", info.glsl_version},
                   {"context_version", fmt::format("{}.{} core", info.major, info.minor)},
                   {"limits",
                    {{"max_fragment_uniform_components", l.max_uniform_components_fragment},
                     {"max_vertex_uniform_components", l.max_uniform_components_vertex},
                     {"max_uniform_block_size", l.max_uniform_block_size},
                     {"max_shader_storage_block_size", l.max_shader_storage_block_size},
                     {"max_texture_size", l.max_texture_size}}},
                   {"timer_query", info.timer_query_bits > 0},
                   {"timer_query_bits", info.timer_query_bits},
                   {"arb_gl_spirv", info.has_extension_arb_gl_spirv},
                   {"arb_get_program_binary", info.has_extension_arb_get_program_binary},
                   {"arb_pipeline_statistics_query", info.has_extension_arb_pipeline_statistics_query},
                   {"arb_shader_clock", info.has_extension_arb_shader_clock},
                   {"software_renderer", is_software_renderer(info.device_extensions, info.renderer)},
                   {"passed_over", info.passed_over}};
    return j;
}

void print_text(const std::vector<EglDevice>& devices, const GlInfo& info) {
    fmt::print("EGL devices:\n");
    if (devices.empty()) fmt::print("  none enumerated (EGL_EXT_device_enumeration missing)\n");
    for (const auto& d : devices)
        fmt::print("  {}{}: {} ({})\n", d.index == info.device_index ? "* " : "  ", d.index, d.name,
                   d.renderer.empty() ? "no GL 4.3 context" : d.renderer);
    const GlLimits& l = info.limits;
    fmt::print("chosen: {} platform{}{}\n", info.platform,
               info.device_index >= 0 ? fmt::format(", device {} ({})", info.device_index, info.device_name) : "",
               is_software_renderer(info.device_extensions, info.renderer) ? ", a software renderer: its timings are the CPU's" : "");
    fmt::print("  vendor        {}\n  renderer      {}\n  version       {} (requested 4.5 core, got {}.{})\n", info.vendor,
               info.renderer, info.version, info.major, info.minor);
    fmt::print("  GLSL          {}\n", info.glsl_version);
    fmt::print("  uniform components  fragment {}, vertex {}\n", l.max_uniform_components_fragment,
               l.max_uniform_components_vertex);
    fmt::print("  UBO size      {} bytes\n  SSBO size     {} bytes\n  texture size  {}\n", l.max_uniform_block_size,
               l.max_shader_storage_block_size, l.max_texture_size);
    fmt::print("  GL_TIME_ELAPSED  {}\n", info.timer_query_bits > 0 ? fmt::format("yes, {} bits", info.timer_query_bits) : "no");
    fmt::print("  ARB_gl_spirv {}, ARB_get_program_binary {}\n", info.has_extension_arb_gl_spirv ? "yes" : "no",
               info.has_extension_arb_get_program_binary ? "yes" : "no");
    fmt::print("  ARB_pipeline_statistics_query {}, ARB_shader_clock {}\n",
               info.has_extension_arb_pipeline_statistics_query ? "yes" : "no", info.has_extension_arb_shader_clock ? "yes" : "no");
}

}  // namespace

Command add_info(CLI::App& app, const CommonOptions& common) {
    auto* sub = app.add_subcommand("info", "list EGL devices and describe the chosen GL context");
    auto json = std::make_shared<bool>(false);
    sub->add_flag("--json", *json, "print JSON instead of text");
    return {sub, [&common, json] {
                const auto devices = GlContext::list_devices();
                const GlContext context(context_options(common));
                print_passed_over(context.info());
                if (*json) fmt::print("{}\n", to_json(devices, context.info()).dump(2));
                else print_text(devices, context.info());
                return 0;
            }};
}

}  // namespace litbench::cli
