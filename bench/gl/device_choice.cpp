// Which EGL device litbench takes and what it says about it: hardware before
// software, a software renderer named as such, and the memory a run may use.
#include <unistd.h>

#include <fmt/core.h>

#include "gl/context.hpp"
#include "gl/extension_words.hpp"

namespace litbench {

std::vector<int> device_try_order(const std::vector<bool>& software) {
    std::vector<int> order;
    for (const bool wanted : {false, true})
        for (std::size_t i = 0; i < software.size(); ++i)
            if (software[i] == wanted) order.push_back(static_cast<int>(i));
    return order;
}

bool is_software_renderer(std::string_view device_extensions, std::string_view renderer) {
    if (has_word(std::string(device_extensions).c_str(), "EGL_MESA_device_software")) return true;
    const std::string name = lower(std::string(renderer));
    for (const char* software : {"llvmpipe", "softpipe", "swrast", "swiftshader", "microsoft basic render"})
        if (name.find(software) != std::string::npos) return true;
    return false;
}

std::string software_renderer_warning(const GlInfo& info) {
    if (!is_software_renderer(info.device_extensions, info.renderer)) return {};
    return fmt::format(
        "WARNING: measuring on a software renderer ({}, EGL {} '{}'): its timings are the CPU's, not a GPU's. "
        "If this machine has a GPU, its EGL driver was not found (is its EGL vendor library installed, "
        "e.g. /usr/share/glvnd/egl_vendor.d/10_nvidia.json?); `litbench info` lists the devices",
        info.renderer, info.platform, info.device_name);
}

std::string hardware_refusal(const GlInfo& info) {
    if (!is_software_renderer(info.device_extensions, info.renderer)) return {};
    std::string passed;
    for (const std::string& p : info.passed_over) passed += "; passed over " + p;
    return fmt::format("--require-hardware: no hardware GPU gave an OpenGL 4.3 context: took {} '{}' ({}), a software renderer{}",
                       info.platform, info.device_name, info.renderer,
                       passed.empty() ? "; no other EGL device was tried (`litbench info` lists them)" : passed);
}

std::uint64_t default_memory_budget(std::uint64_t dedicated_gpu_bytes) {
    const auto pages = ::sysconf(_SC_PHYS_PAGES), page_size = ::sysconf(_SC_PAGESIZE);
    const std::uint64_t half = pages > 0 && page_size > 0 ? static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page_size) / 2 : 0;
    return dedicated_gpu_bytes > 0 && (half == 0 || dedicated_gpu_bytes < half) ? dedicated_gpu_bytes : half;
}

}  // namespace litbench
