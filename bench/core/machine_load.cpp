#include "core/machine_load.hpp"

#include <fstream>
#include <string>

namespace litbench {

MachineLoad machine_load() {
    MachineLoad load;
    std::ifstream("/proc/loadavg") >> load.load_1min >> load.load_5min >> load.load_15min;
    // cpufreq where there is a driver; a virtual machine often has none, but /proc/cpuinfo still says what it runs at.
    if (double khz = 0; std::ifstream("/sys/devices/system/cpu/cpu0/cpufreq/scaling_cur_freq") >> khz) {
        load.cpu_mhz = khz / 1000;
        return load;
    }
    std::ifstream cpuinfo("/proc/cpuinfo");
    for (std::string line; std::getline(cpuinfo, line);)
        if (line.starts_with("cpu MHz")) {
            if (const auto colon = line.find(':'); colon != std::string::npos) load.cpu_mhz = std::stod(line.substr(colon + 1));
            break;
        }
    return load;
}

}  // namespace litbench
