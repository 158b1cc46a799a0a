#pragma once
// What this litbench binary is: its version and the commit it was built from.
#include <string>

#include <nlohmann/json.hpp>

namespace litbench {

struct BuildInfo {
    std::string version;     // the CMake project version
    std::string git_commit;  // `git describe --always --dirty` at build time; "unknown" without git
    bool git_dirty = false;  // the tree had uncommitted changes
};

BuildInfo build_info();

}  // namespace litbench
