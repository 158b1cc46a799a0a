// Linked into litbench only in the sanitizer build (LITBENCH_SANITIZE).
// LeakSanitizer names a leak's module only while that module is mapped, and
// GLFW unloads the GLX driver and the X libraries it opened in glfwTerminate,
// so the driver's exit-time leaks lost their module name and slipped past
// tests/lsan.supp's rules, which match by module alone. With dlclose a no-op
// every library stays mapped until exit and those rules apply; nothing else
// changes (docs/hardening.md).
extern "C" int dlclose(void*) { return 0; }
