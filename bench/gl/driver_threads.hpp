#pragma once
// Threaded GL drivers (Mesa's glthread, NVIDIA's threaded optimisations)
// return from a draw call once it is queued for a driver thread: a CPU clock
// around the draw calls then reads marshalling, not submission, and the
// driver thread competes with the caller for cores. litbench measures with
// them off. They are read from the environment when a context is made, so
// this runs before the first EGL call.
#include <string>
#include <vector>

namespace litbench {

struct DriverSetting {
    std::string name, value;
    std::string before;  // the environment's value before ("" where unset)
};

// Mesa: mesa_glthread (driconf, docs.mesa3d.org/envvars.html); NVIDIA:
// __GL_THREADED_OPTIMIZATIONS (the driver README's environment variables).
// Sets both in this process's environment and says what each was.
std::vector<DriverSetting> turn_off_driver_threads();

}  // namespace litbench
