#pragma once
// The GPU's clock, performance state, temperature, power and energy, read
// before and after each visit where the driver reports them: NVML for
// NVIDIA (libnvidia-ml.so.1, loaded at run time, so the build needs no
// CUDA), sysfs for AMD (amdgpu) and Intel (i915). A visit whose clock sat
// below 75% of the device's default clock is flagged as throttled: nvbench's
// rule (--throttle-threshold, default 75%). Nothing is read on a software
// renderer: its clock is the CPU's, which the results' machine load records.
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

namespace litbench {

struct GpuReading {
    std::optional<double> clock_mhz;          // the graphics clock now
    std::optional<double> default_clock_mhz;  // what the device runs at unthrottled
    std::optional<int> pstate;                // NVIDIA's P-state (0 fastest)
    std::optional<double> temperature_c, power_w;
    std::optional<double> energy_j;           // a counter since the driver loaded
};

class GpuSensor {
public:
    virtual ~GpuSensor() = default;
    virtual GpuReading read() = 0;
    virtual std::string source() const = 0;  // "NVML", "sysfs card0 (amdgpu)", ...
};

// The sensor for the GL context's device: NVML where GL_VENDOR is NVIDIA's
// and the library loads (the NVML device whose name begins GL_RENDERER, else
// the first), else the first DRM card under `drm_root` with the vendor's PCI
// id; nullptr where nothing reports.
std::unique_ptr<GpuSensor> open_gpu_sensor(const std::string& gl_vendor, const std::string& gl_renderer,
                                           const std::filesystem::path& drm_root = "/sys/class/drm");
// NVML's, or nullptr where libnvidia-ml.so.1 is absent or finds no device (nvml_sensor.cpp).
std::unique_ptr<GpuSensor> open_nvml_sensor(const std::string& gl_renderer);

// Below 75% of the default clock; false where either is unknown.
bool throttled(const GpuReading& reading);

}  // namespace litbench
