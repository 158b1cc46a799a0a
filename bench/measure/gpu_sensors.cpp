#include "measure/gpu_sensors.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include <fmt/core.h>

namespace litbench {
namespace {

namespace fs = std::filesystem;

constexpr double throttle_share = 0.75;

std::optional<double> number_in(const fs::path& file, double scale) {
    std::ifstream in(file);
    double value = 0;
    if (in >> value) return value * scale;
    return std::nullopt;
}

std::string text_of(const fs::path& file) {
    std::ifstream in(file);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::string lower(std::string text) {
    std::ranges::transform(text, text.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return text;
}

// amdgpu's pp_dpm_sclk: one "N: 2482Mhz" line per level, the current one starred.
void read_dpm_levels(const fs::path& file, GpuReading& r) {
    std::istringstream lines(text_of(file));
    for (std::string line; std::getline(lines, line);) {
        const auto colon = line.find(':');
        if (colon == std::string::npos) continue;
        const double mhz = std::strtod(line.c_str() + colon + 1, nullptr);
        if (!(mhz > 0)) continue;
        r.default_clock_mhz = std::max(r.default_clock_mhz.value_or(0), mhz);
        if (line.find('*') != std::string::npos) r.clock_mhz = mhz;
    }
}

enum class DrmVendor { amd, intel };

class SysfsSensor final : public GpuSensor {
public:
    SysfsSensor(fs::path card, DrmVendor vendor) : card_(std::move(card)), vendor_(vendor) {
        const fs::path hwmon = card_ / "device" / "hwmon";
        std::error_code ec;
        for (const auto& entry : fs::directory_iterator(hwmon, ec)) hwmon_ = entry.path();
    }
    GpuReading read() override {
        GpuReading r;
        if (vendor_ == DrmVendor::amd) read_dpm_levels(card_ / "device" / "pp_dpm_sclk", r);
        else r.clock_mhz = number_in(card_ / "gt_cur_freq_mhz", 1), r.default_clock_mhz = number_in(card_ / "gt_RP0_freq_mhz", 1);
        if (hwmon_.empty()) return r;
        r.temperature_c = number_in(hwmon_ / "temp1_input", 1e-3);
        r.power_w = number_in(hwmon_ / "power1_average", 1e-6);
        if (!r.power_w) r.power_w = number_in(hwmon_ / "power1_input", 1e-6);
        r.energy_j = number_in(hwmon_ / "energy1_input", 1e-6);
        return r;
    }
    std::string source() const override {
        return fmt::format("sysfs {} ({})", card_.filename().string(), vendor_ == DrmVendor::amd ? "amdgpu" : "i915");
    }

private:
    fs::path card_, hwmon_;
    DrmVendor vendor_;
};

std::optional<DrmVendor> drm_vendor_of(const std::string& gl_vendor) {
    const std::string v = lower(gl_vendor);
    if (v.find("intel") != std::string::npos) return DrmVendor::intel;
    if (v.find("amd") != std::string::npos || v.find("ati technologies") != std::string::npos) return DrmVendor::amd;
    return std::nullopt;
}

}  // namespace

std::unique_ptr<GpuSensor> open_gpu_sensor(const std::string& gl_vendor, const std::string& gl_renderer, const fs::path& drm_root) {
    if (lower(gl_vendor).find("nvidia") != std::string::npos) return open_nvml_sensor(gl_renderer);
    const std::optional<DrmVendor> vendor = drm_vendor_of(gl_vendor);
    if (!vendor) return nullptr;
    const std::string pci_id = *vendor == DrmVendor::amd ? "0x1002" : "0x8086";
    std::vector<fs::path> cards;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(drm_root, ec)) {
        const std::string name = entry.path().filename().string();
        if (name.starts_with("card") && name.find('-') == std::string::npos &&
            text_of(entry.path() / "device" / "vendor").starts_with(pci_id))
            cards.push_back(entry.path());
    }
    if (cards.empty()) return nullptr;
    std::ranges::sort(cards);
    return std::make_unique<SysfsSensor>(cards.front(), *vendor);
}

bool throttled(const GpuReading& r) {
    return r.clock_mhz && r.default_clock_mhz && *r.default_clock_mhz > 0 && *r.clock_mhz < throttle_share * *r.default_clock_mhz;
}

}  // namespace litbench
