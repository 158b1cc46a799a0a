#pragma once
// Case ids as file names: "multilight/ubo@multilight/lights=8" becomes
// "multilight_ubo@multilight_lights=8". The report finds images by the same rule.
#include <algorithm>
#include <string>

namespace litbench {

inline std::string case_file_stem(std::string case_id) {
    std::ranges::replace(case_id, '/', '_');
    return case_id;
}

}  // namespace litbench
