#pragma once
// A headless OpenGL 4.3+ core context through EGL: the device platform first
// (NVIDIA, Mesa's DRM and software devices), Mesa's surfaceless platform as
// the fallback. The context is the only global GL state litbench has; it is
// owned here and made current on construction. The viewer's window context,
// made by GLFW, is adopted instead (adopt_current): same info and error
// reporting, nothing owned.
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace litbench {

struct EglDevice {
    int index = 0;
    std::string name;        // DRM node, EGL_EXT_device_query_name, or "software"
    std::string renderer;    // GL_RENDERER of a probe context; empty if probing failed
    std::string extensions;  // EGL device extensions
};

struct GlLimits {
    int max_uniform_components_fragment = 0;
    int max_uniform_components_vertex = 0;
    int max_uniform_block_size = 0;
    long long max_shader_storage_block_size = 0;
    int max_texture_size = 0;
    int max_renderbuffer_size = 0;
    int max_fragment_uniform_blocks = 0;
    int max_fragment_storage_blocks = 0;
    // Not a GL query: the memory one case may take (meshes, lights, images,
    // host and device together); 0 means unbounded.
    std::uint64_t memory_budget_bytes = 0;
};

// The least any OpenGL 4.3 context offers (the specification's table 23 minimums):
// what a program can be assembled for without a device.
inline constexpr GlLimits gl43_minimum_limits{.max_uniform_components_fragment = 1024,
                                              .max_uniform_components_vertex = 1024,
                                              .max_uniform_block_size = 16384,
                                              .max_shader_storage_block_size = 1 << 24,
                                              .max_texture_size = 16384,
                                              .max_renderbuffer_size = 16384,
                                              .max_fragment_uniform_blocks = 12,
                                              .max_fragment_storage_blocks = 8};

struct GlInfo {
    std::string platform;  // "device" or "surfaceless"
    int device_index = -1;
    std::string device_name;
    std::string device_extensions;  // EGL device extensions; empty on the surfaceless platform
    std::string vendor, renderer, version, glsl_version;
    int major = 0, minor = 0;
    GlLimits limits;
    int timer_query_bits = 0;  // GL_QUERY_COUNTER_BITS of GL_TIME_ELAPSED; 0: no timer
    bool has_extension_arb_gl_spirv = false;
    bool has_extension_arb_get_program_binary = false;
    bool has_extension_arb_pipeline_statistics_query = false;  // or GL 4.6, which has it in core
    bool has_extension_arb_shader_clock = false;
    bool debug_context = false;  // made with EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR
    // Each place the default walk tried before the one it took, and why it
    // gave no context ("device 0 (/dev/dri/renderD128): eglInitialize failed ...").
    std::vector<std::string> passed_over;
};

struct ContextOptions {
    // Empty: the first device that gives a context. A number: that device's
    // index. Otherwise a case-insensitive substring of the device name or
    // renderer.
    std::string device;
    bool debug_output = true;
    // A debug context (EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR) may take a driver's
    // slower, validating path; run measures in a context without it, where
    // debug output is whatever the driver still reports.
    bool debug_context = true;
    bool synchronous_debug_output = true;  // run turns it off: see enable_debug_output
    // Listing devices: the display is terminated with the context where this
    // context initialised it, so that probing every card leaves nothing behind.
    bool probe = false;
    // GlLimits::memory_budget_bytes; unset: default_memory_budget().
    std::optional<std::uint64_t> memory_budget_bytes;
};

// Half the machine's memory, and no more than the GPU's own memory where the
// driver reports it (GL_NVX_gpu_memory_info): a case past it would swap or fail.
std::uint64_t default_memory_budget(std::uint64_t dedicated_gpu_bytes);

// The order the default device walk tries EGL devices in, given which are
// software (EGL_MESA_device_software): hardware first, each in EGL's order.
std::vector<int> device_try_order(const std::vector<bool>& software);
// A software rasteriser: by its EGL device extension, or by its GL_RENDERER
// where there is no device (the surfaceless platform).
bool is_software_renderer(std::string_view device_extensions, std::string_view renderer);
// The loud warning for a run measuring on a software renderer; empty otherwise.
std::string software_renderer_warning(const GlInfo& info);
// For --require-hardware: why this context is not a hardware GPU's, naming
// the device taken and every one passed over with its reason; empty on hardware.
std::string hardware_refusal(const GlInfo& info);

class GlContext {
public:
    explicit GlContext(const ContextOptions& options = {});
    ~GlContext();
    GlContext(const GlContext&) = delete;
    GlContext& operator=(const GlContext&) = delete;

    // The context current on this thread (a window's, made by GLFW): fills
    // info() and installs the KHR_debug callback as the constructor does, but
    // neither owns nor destroys the context. `platform` names where it came
    // from (for info().platform). A context must be current: epoxy aborts otherwise.
    static GlContext adopt_current(const std::string& platform, bool debug_output = true);

    const GlInfo& info() const { return info_; }
    // Construction makes a context current; with several, this switches back.
    void make_current() const;

    // KHR_debug errors seen since the last call become one DeviceError that
    // names the stage; warnings were already printed.
    void throw_pending_errors(const std::string& stage);

    static std::vector<EglDevice> list_devices();

private:
    struct Adopt {};
    GlContext(Adopt, const std::string& platform, bool debug_output);
    void read_info();

    struct Impl;
    std::unique_ptr<Impl> impl_;
    GlInfo info_;
};

}  // namespace litbench
