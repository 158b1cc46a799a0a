// NVML through dlopen: litbench builds and runs without the NVIDIA driver's
// development files, and reads the clocks wherever libnvidia-ml.so.1 is.
// The signatures are NVML's (NVIDIA Management Library API Reference,
// docs.nvidia.com/deploy/nvml-api): every call returns nvmlReturn_t, 0 on success.
#include <dlfcn.h>

#include <memory>

#include "measure/gpu_sensors.hpp"

namespace litbench {
namespace {

using Device = void*;  // nvmlDevice_t
constexpr int graphics_clock = 0;  // NVML_CLOCK_GRAPHICS
constexpr int gpu_temperature = 0;  // NVML_TEMPERATURE_GPU

struct CloseLibrary {
    void operator()(void* library) const { dlclose(library); }
};
using Library = std::unique_ptr<void, CloseLibrary>;

template <class Function>
Function* symbol(void* library, const char* name) {
    return reinterpret_cast<Function*>(dlsym(library, name));
}

struct NvmlFunctions {
    int (*init)() = nullptr;
    int (*shutdown)() = nullptr;
    int (*count)(unsigned*) = nullptr;
    int (*handle)(unsigned, Device*) = nullptr;
    int (*name)(Device, char*, unsigned) = nullptr;
    int (*clock)(Device, int, unsigned*) = nullptr;
    int (*default_clock)(Device, int, unsigned*) = nullptr;
    int (*max_clock)(Device, int, unsigned*) = nullptr;
    int (*pstate)(Device, int*) = nullptr;
    int (*temperature)(Device, int, unsigned*) = nullptr;
    int (*power_mw)(Device, unsigned*) = nullptr;
    int (*energy_mj)(Device, unsigned long long*) = nullptr;

    explicit NvmlFunctions(void* l)
        : init(symbol<int()>(l, "nvmlInit_v2")), shutdown(symbol<int()>(l, "nvmlShutdown")),
          count(symbol<int(unsigned*)>(l, "nvmlDeviceGetCount_v2")),
          handle(symbol<int(unsigned, Device*)>(l, "nvmlDeviceGetHandleByIndex_v2")),
          name(symbol<int(Device, char*, unsigned)>(l, "nvmlDeviceGetName")),
          clock(symbol<int(Device, int, unsigned*)>(l, "nvmlDeviceGetClockInfo")),
          default_clock(symbol<int(Device, int, unsigned*)>(l, "nvmlDeviceGetDefaultApplicationsClock")),
          max_clock(symbol<int(Device, int, unsigned*)>(l, "nvmlDeviceGetMaxClockInfo")),
          pstate(symbol<int(Device, int*)>(l, "nvmlDeviceGetPerformanceState")),
          temperature(symbol<int(Device, int, unsigned*)>(l, "nvmlDeviceGetTemperature")),
          power_mw(symbol<int(Device, unsigned*)>(l, "nvmlDeviceGetPowerUsage")),
          energy_mj(symbol<int(Device, unsigned long long*)>(l, "nvmlDeviceGetTotalEnergyConsumption")) {}
    bool usable() const { return init && shutdown && count && handle && name && clock; }
};

// A reading where the call exists and succeeds; nothing otherwise.
template <class Value, class Function, class... Arguments>
std::optional<double> reading(Function* f, double scale, Arguments... arguments) {
    Value value{};
    if (f && f(arguments..., &value) == 0) return static_cast<double>(value) * scale;
    return std::nullopt;
}

class NvmlSensor final : public GpuSensor {
public:
    NvmlSensor(Library library, NvmlFunctions f, Device device)
        : library_(std::move(library)), f_(f), device_(device) {}
    ~NvmlSensor() override { f_.shutdown(); }
    NvmlSensor(const NvmlSensor&) = delete;
    NvmlSensor& operator=(const NvmlSensor&) = delete;

    GpuReading read() override {
        GpuReading r;
        r.clock_mhz = reading<unsigned>(f_.clock, 1, device_, graphics_clock);
        r.default_clock_mhz = reading<unsigned>(f_.default_clock, 1, device_, graphics_clock);
        if (!r.default_clock_mhz) r.default_clock_mhz = reading<unsigned>(f_.max_clock, 1, device_, graphics_clock);
        if (const auto p = reading<int>(f_.pstate, 1, device_)) r.pstate = static_cast<int>(*p);
        r.temperature_c = reading<unsigned>(f_.temperature, 1, device_, gpu_temperature);
        r.power_w = reading<unsigned>(f_.power_mw, 1e-3, device_);
        r.energy_j = reading<unsigned long long>(f_.energy_mj, 1e-3, device_);
        return r;
    }
    std::string source() const override { return "NVML"; }

private:
    Library library_;
    NvmlFunctions f_;
    Device device_;
};

}  // namespace

std::unique_ptr<GpuSensor> open_nvml_sensor(const std::string& gl_renderer) {
    Library library(dlopen("libnvidia-ml.so.1", RTLD_NOW | RTLD_LOCAL));
    if (!library) return nullptr;
    const NvmlFunctions f(library.get());
    if (!f.usable() || f.init() != 0) return nullptr;
    unsigned count = 0;
    Device chosen = nullptr;
    if (f.count(&count) == 0)
        for (unsigned i = 0; i < count; ++i) {
            Device d = nullptr;
            char name[96] = {};
            if (f.handle(i, &d) != 0) continue;
            if (!chosen) chosen = d;
            if (f.name(d, name, sizeof name) == 0 && gl_renderer.starts_with(name)) {
                chosen = d;
                break;
            }
        }
    if (!chosen) {
        f.shutdown();
        return nullptr;
    }
    return std::make_unique<NvmlSensor>(std::move(library), f, chosen);
}

}  // namespace litbench
