#pragma once
// A headless OpenGL 4.3+ core context through EGL: the device platform first
// (NVIDIA, Mesa's DRM and software devices), Mesa's surfaceless platform as
// the fallback. The context is the only global GL state litbench has; it is
// owned here and made current on construction. The viewer's window context,
// made by GLFW, is adopted instead (adopt_current): same info and error
// reporting, nothing owned.
#include <memory>
#include <string>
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
    int max_fragment_uniform_blocks = 0;
    int max_fragment_storage_blocks = 0;
};

struct GlInfo {
    std::string platform;  // "device" or "surfaceless"
    int device_index = -1;
    std::string device_name;
    std::string vendor, renderer, version, glsl_version;
    int major = 0, minor = 0;
    GlLimits limits;
    int timer_query_bits = 0;  // GL_QUERY_COUNTER_BITS of GL_TIME_ELAPSED; 0: no timer
    bool has_extension_arb_gl_spirv = false;
    bool has_extension_arb_get_program_binary = false;
};

struct ContextOptions {
    // Empty: the first device that gives a context. A number: that device's
    // index. Otherwise a case-insensitive substring of the device name or
    // renderer.
    std::string device;
    bool debug_output = true;
    bool synchronous_debug_output = true;  // run turns it off: see enable_debug_output
};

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
