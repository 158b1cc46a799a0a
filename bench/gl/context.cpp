#include "gl/context.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <mutex>
#include <optional>


#include <epoxy/egl.h>
#include <epoxy/gl.h>
#include <fmt/core.h>

#include "core/error.hpp"
#include "gl/extension_words.hpp"

#ifndef EGL_RENDERER_EXT
#define EGL_RENDERER_EXT 0x335F  // EGL_EXT_device_query_name; absent from older headers
#endif

namespace litbench {
namespace {

struct Version {
    int major, minor;
};
// 4.5 is what the lecture's shaders target; 4.3 is the floor for SSBOs and
// KHR_debug in core.
constexpr Version wanted_versions[] = {{4, 5}, {4, 4}, {4, 3}};

bool has_client_extension(std::string_view name) {
    return has_word(eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS), name);
}

std::vector<EGLDeviceEXT> query_devices() {
    if (!has_client_extension("EGL_EXT_device_enumeration") && !has_client_extension("EGL_EXT_device_base"))
        return {};
    EGLint count = 0;
    if (!eglQueryDevicesEXT(0, nullptr, &count) || count <= 0) return {};
    std::vector<EGLDeviceEXT> devices(static_cast<std::size_t>(count));
    eglQueryDevicesEXT(count, devices.data(), &count);
    devices.resize(static_cast<std::size_t>(count));
    return devices;
}

std::string device_name(EGLDeviceEXT device) {
    const char* extensions = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
    if (has_word(extensions, "EGL_EXT_device_query_name"))
        if (const char* name = eglQueryDeviceStringEXT(device, EGL_RENDERER_EXT)) return name;
    if (has_word(extensions, "EGL_EXT_device_drm"))
        if (const char* file = eglQueryDeviceStringEXT(device, EGL_DRM_DEVICE_FILE_EXT)) return file;
    if (has_word(extensions, "EGL_MESA_device_software")) return "software";
    return "unnamed";
}

std::string device_extensions(EGLDeviceEXT device) {
    const char* extensions = eglQueryDeviceStringEXT(device, EGL_EXTENSIONS);
    return extensions ? extensions : "";
}

bool device_is_software(EGLDeviceEXT device) {
    return has_word(eglQueryDeviceStringEXT(device, EGL_EXTENSIONS), "EGL_MESA_device_software");
}

std::string gl_string(GLenum name) {
    const auto* text = reinterpret_cast<const char*>(glGetString(name));
    return text ? text : "";
}

// Asynchronous debug output may call back from a driver thread.
struct PendingErrors {
    std::mutex mutex;
    std::vector<std::string> messages;
};

void GLAPIENTRY on_debug_message(GLenum source, GLenum type, GLuint, GLenum, GLsizei, const GLchar* message,
                                 const void* user) {
    // Compile errors are reported by ShaderProgram against the original files.
    if (type != GL_DEBUG_TYPE_ERROR || source == GL_DEBUG_SOURCE_SHADER_COMPILER) return;
    // Mesa and NVIDIA both name the offending entry point in the message.
    fmt::print(stderr, "GL error: {}\n", message);
    auto* pending = static_cast<PendingErrors*>(const_cast<void*>(user));
    const std::lock_guard lock(pending->mutex);
    pending->messages.emplace_back(message);
}

}  // namespace

struct GlContext::Impl {
    EGLDisplay display = EGL_NO_DISPLAY;
    EGLContext context = EGL_NO_CONTEXT;
    // eglInitialize ran here, not in an earlier context on the same display.
    bool initialised_here = false;
    bool release_display_on_destroy = false;  // ContextOptions::probe
    PendingErrors pending_errors;
    // An adopted context outlives this object: the callback must not keep
    // pointing at pending_errors once it is gone.
    bool adopted_with_callback = false;

    ~Impl() {
        if (adopted_with_callback) {
            glDebugMessageCallback(nullptr, nullptr);
            glDisable(GL_DEBUG_OUTPUT);
        }
        if (release_display_on_destroy) release();
        else destroy_context();
    }

    void destroy_context() {
        if (context == EGL_NO_CONTEXT) return;
        if (eglGetCurrentContext() == context) eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, context);
        context = EGL_NO_CONTEXT;
    }

    // The context, and the display too where this object initialised it. A
    // display initialised earlier stays: a device's EGLDisplay is one per
    // process, shared by every context on it, and terminating it would pull
    // it from under them.
    void release() {
        destroy_context();
        if (initialised_here) eglTerminate(display);
        display = EGL_NO_DISPLAY;
        initialised_here = false;
    }

    void open(EGLDisplay candidate) {
        if (candidate == EGL_NO_DISPLAY) throw DeviceError("EGL gives no display for it");
        // Only an initialised display answers; the EGL_NOT_INITIALIZED error it raises otherwise is harmless.
        const bool initialised_before = eglQueryString(candidate, EGL_VERSION) != nullptr;
        EGLint major = 0, minor = 0;
        if (!eglInitialize(candidate, &major, &minor))
            throw DeviceError(fmt::format("eglInitialize failed (EGL error 0x{:x})", eglGetError()));
        display = candidate;
        initialised_here = !initialised_before;
        if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) throw DeviceError("eglBindAPI(EGL_OPENGL_API) failed");
    }

    std::optional<EGLConfig> config() const {
        if (has_word(eglQueryString(display, EGL_EXTENSIONS), "EGL_KHR_no_config_context"))
            return EGLConfig(EGL_NO_CONFIG_KHR);
        const EGLint wanted[] = {EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_NONE};
        EGLConfig found = nullptr;
        EGLint count = 0;
        if (!eglChooseConfig(display, wanted, &found, 1, &count) || count == 0) return std::nullopt;
        return found;
    }

    // Any context at all, to say what the device offers when 4.3 core is refused.
    std::string version_offered(EGLConfig cfg) {
        EGLContext any = eglCreateContext(display, cfg, EGL_NO_CONTEXT, nullptr);
        if (any == EGL_NO_CONTEXT) return "no OpenGL context at all";
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, any);
        std::string offered = "OpenGL " + gl_string(GL_VERSION) + " (" + gl_string(GL_RENDERER) + ")";
        eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
        eglDestroyContext(display, any);
        return offered;
    }

    void create_context(bool debug) {
        const auto cfg = config();
        if (!cfg) throw DeviceError("EGL offers no config with OpenGL rendering");
        for (const Version v : wanted_versions) {
            const EGLint attributes[] = {EGL_CONTEXT_MAJOR_VERSION_KHR, v.major,
                                         EGL_CONTEXT_MINOR_VERSION_KHR, v.minor,
                                         EGL_CONTEXT_OPENGL_PROFILE_MASK_KHR, EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT_KHR,
                                         EGL_CONTEXT_FLAGS_KHR, debug ? EGL_CONTEXT_OPENGL_DEBUG_BIT_KHR : 0,
                                         EGL_NONE};
            context = eglCreateContext(display, *cfg, EGL_NO_CONTEXT, attributes);
            if (context != EGL_NO_CONTEXT) break;
        }
        if (context == EGL_NO_CONTEXT)
            throw InputError("no OpenGL 4.3+ core context on this device; it offers " +
                             version_offered(*cfg));
        if (!eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, context))
            throw DeviceError(fmt::format("eglMakeCurrent without a surface failed (EGL error 0x{:x})", eglGetError()));
    }

    void enable_debug_output(bool synchronous) {
        glEnable(GL_DEBUG_OUTPUT);
        // Synchronous, the message is printed while the offending call is on
        // the stack; but a driver may turn off its threading for it, so the
        // measuring context leaves it off.
        if (synchronous) glEnable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        else glDisable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
        glDebugMessageControl(GL_DONT_CARE, GL_DONT_CARE, GL_DONT_CARE, 0, nullptr, GL_FALSE);
        glDebugMessageControl(GL_DONT_CARE, GL_DEBUG_TYPE_ERROR, GL_DONT_CARE, 0, nullptr, GL_TRUE);
        glDebugMessageCallback(on_debug_message, &pending_errors);
    }
};

namespace {

std::optional<int> parse_index(const std::string& text) {
    int value = 0;
    const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), value);
    if (ec != std::errc() || end != text.data() + text.size()) return std::nullopt;
    return value;
}

int pick_device(const std::string& wanted) {
    const auto devices = GlContext::list_devices();
    const std::string needle = lower(wanted);
    for (const EglDevice& d : devices)
        if (lower(d.name).find(needle) != std::string::npos || lower(d.renderer).find(needle) != std::string::npos)
            return d.index;
    std::string known;
    for (const EglDevice& d : devices) known += fmt::format("\n  {}: {} ({})", d.index, d.name, d.renderer);
    throw InputError(fmt::format("--device '{}' matches no EGL device; devices:{}", wanted,
                                 known.empty() ? " none" : known));
}

// GL_GPU_MEMORY_INFO_DEDICATED_VIDMEM_NVX, in KiB; 0 where the driver does not say.
std::uint64_t dedicated_gpu_bytes() {
    if (!epoxy_has_gl_extension("GL_NVX_gpu_memory_info")) return 0;
    GLint kib = 0;
    glGetIntegerv(0x9047, &kib);
    return static_cast<std::uint64_t>(std::max(kib, 0)) * 1024;
}

// Why each place the walk tried gave no context, raised as one line in the
// first one's kind: a machine offering only GL 3.3 is an InputError (exit 2)
// as before, a driver that fails is a DeviceError.
class WalkFailures {
public:
    void add(const std::string& where, const std::exception& e) {
        each_.push_back(fmt::format("{}: {}", where, e.what()));
        if (first_.empty()) {
            first_ = fmt::format("{}: {}", where, e.what());
            input_error_ = dynamic_cast<const InputError*>(&e) != nullptr;
        } else {
            others_ += fmt::format("{}{}: {}", others_.empty() ? "" : "; ", where, e.what());
        }
    }
    [[noreturn]] void raise() const {
        const std::string message = others_.empty() ? first_ : fmt::format("{} (also tried {})", first_, others_);
        if (input_error_) throw InputError(message);
        throw DeviceError(message);
    }
    const std::vector<std::string>& each() const { return each_; }

private:
    std::vector<std::string> each_;
    std::string first_, others_;
    bool input_error_ = false;
};

void read_limits(GlLimits& limits) {
    glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_COMPONENTS, &limits.max_uniform_components_fragment);
    glGetIntegerv(GL_MAX_VERTEX_UNIFORM_COMPONENTS, &limits.max_uniform_components_vertex);
    glGetIntegerv(GL_MAX_UNIFORM_BLOCK_SIZE, &limits.max_uniform_block_size);
    GLint64 ssbo = 0;
    glGetInteger64v(GL_MAX_SHADER_STORAGE_BLOCK_SIZE, &ssbo);
    limits.max_shader_storage_block_size = ssbo;
    glGetIntegerv(GL_MAX_TEXTURE_SIZE, &limits.max_texture_size);
    glGetIntegerv(GL_MAX_RENDERBUFFER_SIZE, &limits.max_renderbuffer_size);
    glGetIntegerv(GL_MAX_FRAGMENT_UNIFORM_BLOCKS, &limits.max_fragment_uniform_blocks);
    glGetIntegerv(GL_MAX_FRAGMENT_SHADER_STORAGE_BLOCKS, &limits.max_fragment_storage_blocks);
}

}  // namespace

GlContext::GlContext(const ContextOptions& options) : impl_(std::make_unique<Impl>()) {
    impl_->release_display_on_destroy = options.probe;
    const auto devices = query_devices();
    std::optional<int> chosen;
    if (!options.device.empty()) chosen = parse_index(options.device).value_or(-1);
    if (chosen && *chosen < 0) chosen = pick_device(options.device);
    if (chosen && *chosen >= static_cast<int>(devices.size()))
        throw InputError(fmt::format("--device {}: there are {} EGL devices", *chosen, devices.size()));

    // An explicit device must work; the default tries every device, hardware
    // first, then surfaceless. A device that initialises but gives no 4.3
    // core context is released and the walk goes on.
    std::vector<bool> software;
    for (const EGLDeviceEXT device : devices) software.push_back(device_is_software(device));
    const std::vector<int> order = chosen ? std::vector<int>{*chosen} : device_try_order(software);
    WalkFailures failures;
    for (const int i : order) {
        const auto device = devices[static_cast<std::size_t>(i)];
        try {
            impl_->open(eglGetPlatformDisplayEXT(EGL_PLATFORM_DEVICE_EXT, device, nullptr));
            impl_->create_context(options.debug_context);
            info_.platform = "device";
            info_.device_index = i;
            info_.device_name = device_name(device);
            info_.device_extensions = device_extensions(device);
            break;
        } catch (const std::exception& e) {
            impl_->release();
            if (chosen) throw;
            failures.add(fmt::format("device {} ({})", i, device_name(device)), e);
        }
    }
    if (impl_->context == EGL_NO_CONTEXT) {
        try {
            impl_->open(eglGetPlatformDisplayEXT(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr));
            impl_->create_context(options.debug_context);
        } catch (const std::exception& e) {
            impl_->release();
            failures.add("the surfaceless platform", e);
            failures.raise();
        }
        info_.platform = "surfaceless";
        info_.device_name = "surfaceless";
    }
    if (options.debug_output) impl_->enable_debug_output(options.synchronous_debug_output);
    read_info();
    info_.debug_context = options.debug_context;
    info_.passed_over = failures.each();
    if (options.memory_budget_bytes) info_.limits.memory_budget_bytes = *options.memory_budget_bytes;
    throw_pending_errors("context creation");
}

GlContext GlContext::adopt_current(const std::string& platform, bool debug_output) {
    return GlContext(Adopt{}, platform, debug_output);
}

GlContext::GlContext(Adopt, const std::string& platform, bool debug_output) : impl_(std::make_unique<Impl>()) {
    info_.platform = platform;
    info_.device_name = platform;
    read_info();
    // Checked before the callback: below 4.3 there may be no KHR_debug entry points.
    if (info_.major * 10 + info_.minor < 43)
        throw InputError(fmt::format("no OpenGL 4.3+ core context from {}; it gave OpenGL {} ({})", platform,
                                     info_.version, info_.renderer));
    if (debug_output) {
        impl_->enable_debug_output(true);
        impl_->adopted_with_callback = true;
    }
    throw_pending_errors("adopting the " + platform + " context");
}

void GlContext::read_info() {
    info_.vendor = gl_string(GL_VENDOR);
    info_.renderer = gl_string(GL_RENDERER);
    info_.version = gl_string(GL_VERSION);
    info_.glsl_version = gl_string(GL_SHADING_LANGUAGE_VERSION);
    glGetIntegerv(GL_MAJOR_VERSION, &info_.major);
    glGetIntegerv(GL_MINOR_VERSION, &info_.minor);
    read_limits(info_.limits);
    info_.limits.memory_budget_bytes = default_memory_budget(dedicated_gpu_bytes());
    glGetQueryiv(GL_TIME_ELAPSED, GL_QUERY_COUNTER_BITS, &info_.timer_query_bits);
    info_.has_extension_arb_gl_spirv = epoxy_has_gl_extension("GL_ARB_gl_spirv");
    info_.has_extension_arb_get_program_binary = epoxy_has_gl_extension("GL_ARB_get_program_binary");
    info_.has_extension_arb_pipeline_statistics_query =
        epoxy_gl_version() >= 46 || epoxy_has_gl_extension("GL_ARB_pipeline_statistics_query");
    info_.has_extension_arb_shader_clock = epoxy_has_gl_extension("GL_ARB_shader_clock");
}

GlContext::~GlContext() = default;

void GlContext::throw_pending_errors(const std::string& stage) {
    const std::lock_guard lock(impl_->pending_errors.mutex);
    auto& pending = impl_->pending_errors.messages;
    if (pending.empty()) return;
    std::string all;
    for (const auto& e : pending) all += "\n  " + e;
    pending.clear();
    throw DeviceError(fmt::format("GL errors during {}:{}", stage, all));
}

void GlContext::make_current() const {
    if (impl_->context != EGL_NO_CONTEXT && !eglMakeCurrent(impl_->display, EGL_NO_SURFACE, EGL_NO_SURFACE, impl_->context))
        throw DeviceError(fmt::format("eglMakeCurrent failed (EGL error 0x{:x})", eglGetError()));
}

std::vector<EglDevice> GlContext::list_devices() {
    // Probing makes each probe context current; whatever was current before is restored.
    const EGLDisplay current_display = eglGetCurrentDisplay();
    const EGLContext current_context = eglGetCurrentContext();
    const EGLSurface current_draw = eglGetCurrentSurface(EGL_DRAW), current_read = eglGetCurrentSurface(EGL_READ);
    std::vector<EglDevice> listed;
    const auto devices = query_devices();
    for (std::size_t i = 0; i < devices.size(); ++i) {
        EglDevice d;
        d.index = static_cast<int>(i);
        d.name = device_name(devices[i]);
        d.extensions = device_extensions(devices[i]);
        try {
            GlContext probe({.device = std::to_string(i), .debug_output = false, .probe = true});
            d.renderer = probe.info().renderer;
        } catch (const std::exception&) {
            // Listed all the same: a device that gives no context is worth seeing in `info`.
        }
        listed.push_back(std::move(d));
    }
    if (current_context != EGL_NO_CONTEXT) eglMakeCurrent(current_display, current_draw, current_read, current_context);
    return listed;
}

}  // namespace litbench
