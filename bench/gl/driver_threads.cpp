#include "gl/driver_threads.hpp"

#include <cstdlib>

namespace litbench {

std::vector<DriverSetting> turn_off_driver_threads() {
    std::vector<DriverSetting> set;
    for (const auto& [name, value] : {std::pair{"mesa_glthread", "false"}, {"__GL_THREADED_OPTIMIZATIONS", "0"}}) {
        const char* before = std::getenv(name);
        set.push_back({name, value, before ? before : ""});
        ::setenv(name, value, 1);
    }
    return set;
}

}  // namespace litbench
