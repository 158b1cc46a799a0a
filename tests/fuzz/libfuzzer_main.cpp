// libFuzzer's entry point for one target, chosen at build time by
// LITBENCH_FUZZ_TARGET (tests/CMakeLists.txt builds one executable per target).
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "fuzz/fuzz_targets.hpp"

namespace {

const litbench::fuzz::Target& chosen() {
    for (const auto& target : litbench::fuzz::targets())
        if (std::string_view(target.name) == LITBENCH_FUZZ_TARGET) return target;
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const litbench::fuzz::Target& target = chosen();
    target.run(std::string_view(reinterpret_cast<const char*>(data), size));
    return 0;
}
