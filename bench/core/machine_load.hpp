#pragma once
// How busy the machine is, as Linux reports it: a run records it at its start
// and end, so a reader can tell a busy or throttled machine from a slow variant.
#include <optional>
#include <string>

namespace litbench {

struct MachineLoad {
    double load_1min = 0, load_5min = 0, load_15min = 0;  // /proc/loadavg
    std::optional<double> cpu_mhz;  // the first CPU's current frequency, where the kernel exposes one
};

MachineLoad machine_load();

// /proc/cpuinfo's first "model name"; empty where it has none. The history
// tells machines apart by it: a renderer string alone names llvmpipe on any CPU.
std::string cpu_model();

}  // namespace litbench
