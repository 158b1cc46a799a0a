#pragma once
// GLFW: the library's process-wide lifetime and one window holding an
// OpenGL 4.3+ core context. Key presses are queued, not handled in GLFW's
// callback, so whatever a key does (and throws) happens outside C frames.
#include <memory>
#include <string>
#include <utility>
#include <vector>

struct GLFWwindow;

namespace litbench::view {

// glfwInit .. glfwTerminate. InputError when there is no display to open.
class GlfwSession {
public:
    GlfwSession();
    ~GlfwSession();
    GlfwSession(const GlfwSession&) = delete;
    GlfwSession& operator=(const GlfwSession&) = delete;
};

struct KeyPress {
    int key = 0;   // GLFW_KEY_*
    int mods = 0;  // GLFW_MOD_*
};

class Window {
public:
    // A fixed-size window whose context is made current. Tries GLFW's native
    // context API (GLX on X11) and then EGL, each at 4.5, 4.4, 4.3.
    Window(int width, int height, const std::string& title);
    ~Window();
    Window(Window&&) noexcept;
    Window& operator=(Window&&) noexcept;

    const std::string& context_api() const { return api_; }  // "glx" or "egl", for GlInfo::platform
    bool should_close() const;
    std::pair<int, int> framebuffer_size() const;
    void set_title(const std::string& title);
    void swap_buffers();
    void swap_interval(int interval);

    // Polls events and returns the keys pressed since the last call, in order.
    std::vector<KeyPress> poll_keys();

private:
    struct Handle;
    std::unique_ptr<Handle> handle_;
    std::string api_;
};

}  // namespace litbench::view
