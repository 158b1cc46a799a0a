#include "view/window.hpp"

#include <cstdlib>

#include <GLFW/glfw3.h>
#include <fmt/core.h>

#include "core/error.hpp"

namespace litbench::view {
namespace {

// GLFW's error callback carries no user pointer, so its last message lives
// here, to be quoted by the exception that follows the failing call.
std::string last_glfw_error;

void remember_error(int, const char* description) { last_glfw_error = description ? description : ""; }

InputError needs_display(const std::string& why) {
    return InputError(fmt::format("view needs a display ({}); run it under xvfb-run or use `litbench render`", why));
}

struct Version {
    int major, minor;
};
// As GlContext: 4.5 for the lecture's shaders, 4.3 the floor for SSBOs and KHR_debug.
constexpr Version wanted_versions[] = {{4, 5}, {4, 4}, {4, 3}};

struct Api {
    int hint;
    const char* name;
};
// GLX first (GLFW's default on X11); Mesa may offer a newer core profile through EGL.
constexpr Api context_apis[] = {{GLFW_NATIVE_CONTEXT_API, "glx"}, {GLFW_EGL_CONTEXT_API, "egl"}};

void window_hints(Api api, Version version) {
    glfwDefaultWindowHints();
    glfwWindowHint(GLFW_CONTEXT_CREATION_API, api.hint);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, version.major);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, version.minor);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, GLFW_TRUE);
    // One window pixel per target texel; the target's size is part of the case.
    glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
    // The presenter writes encoded bytes itself: no multisampling, depth or stencil.
    glfwWindowHint(GLFW_SAMPLES, 0);
    glfwWindowHint(GLFW_DEPTH_BITS, 0);
    glfwWindowHint(GLFW_STENCIL_BITS, 0);
}

}  // namespace

GlfwSession::GlfwSession() {
    if (std::getenv("DISPLAY") == nullptr && std::getenv("WAYLAND_DISPLAY") == nullptr)
        throw needs_display("DISPLAY is not set");
    glfwSetErrorCallback(remember_error);
    if (glfwInit() != GLFW_TRUE) throw needs_display("GLFW cannot start: " + last_glfw_error);
}

GlfwSession::~GlfwSession() { glfwTerminate(); }

struct Window::Handle {
    GLFWwindow* window = nullptr;
    std::vector<KeyPress> keys;

    ~Handle() {
        if (window != nullptr) glfwDestroyWindow(window);
    }
};

Window::Window(int width, int height, const std::string& title) : handle_(std::make_unique<Handle>()) {
    std::string tried;
    for (const Api api : context_apis) {
        for (const Version version : wanted_versions) {
            window_hints(api, version);
            handle_->window = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
            if (handle_->window != nullptr) {
                api_ = api.name;
                break;
            }
            tried += fmt::format("\n  {} {}.{}: {}", api.name, version.major, version.minor, last_glfw_error);
        }
        if (handle_->window != nullptr) break;
    }
    if (handle_->window == nullptr) throw InputError("no window with an OpenGL 4.3+ core context:" + tried);
    glfwMakeContextCurrent(handle_->window);
    // The handle, not the Window, is the user pointer: it stays put when the Window moves.
    glfwSetWindowUserPointer(handle_->window, handle_.get());
    glfwSetKeyCallback(handle_->window, [](GLFWwindow* window, int key, int, int action, int mods) {
        if (action != GLFW_PRESS) return;
        static_cast<Handle*>(glfwGetWindowUserPointer(window))->keys.push_back({key, mods});
    });
}

Window::~Window() = default;
Window::Window(Window&&) noexcept = default;
Window& Window::operator=(Window&&) noexcept = default;

bool Window::should_close() const { return glfwWindowShouldClose(handle_->window) == GLFW_TRUE; }

std::pair<int, int> Window::framebuffer_size() const {
    int width = 0, height = 0;
    glfwGetFramebufferSize(handle_->window, &width, &height);
    return {width, height};
}

void Window::set_title(const std::string& title) { glfwSetWindowTitle(handle_->window, title.c_str()); }

void Window::swap_buffers() { glfwSwapBuffers(handle_->window); }

void Window::swap_interval(int interval) { glfwSwapInterval(interval); }

std::vector<KeyPress> Window::poll_keys() {
    glfwPollEvents();
    return std::exchange(handle_->keys, {});
}

}  // namespace litbench::view
