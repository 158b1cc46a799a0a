#include "core/machine_load.hpp"

#include <fstream>
#include <string>

namespace litbench {
namespace {

// The value of the first /proc/cpuinfo line starting with `key`, trimmed; empty without one.
std::string cpuinfo_value(const std::string& key) {
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);) {
        if (!line.starts_with(key)) continue;
        const auto colon = line.find(':');
        const auto start = colon == std::string::npos ? std::string::npos : line.find_first_not_of(' ', colon + 1);
        return start == std::string::npos ? "" : line.substr(start);
    }
    return "";
}

}  // namespace

MachineLoad machine_load() {
    MachineLoad load;
    std::ifstream("/proc/loadavg") >> load.load_1min >> load.load_5min >> load.load_15min;
    // cpufreq where there is a driver; a virtual machine often has none, but /proc/cpuinfo still says what it runs at.
    if (double khz = 0; std::ifstream("/sys/devices/system/cpu/cpu0/cpufreq/scaling_cur_freq") >> khz) {
        load.cpu_mhz = khz / 1000;
        return load;
    }
    if (const std::string mhz = cpuinfo_value("cpu MHz"); !mhz.empty()) load.cpu_mhz = std::stod(mhz);
    return load;
}

std::string cpu_model() { return cpuinfo_value("model name"); }

}  // namespace litbench
