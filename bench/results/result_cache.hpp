#pragma once
// Measurements whose inputs are unchanged are reused: a case's key hashes
// everything that can change its numbers (the assembled GLSL, the scene file,
// the axes and size, the device and driver, the harness settings). One JSON
// file per key under the cache folder; `run --force` measures again.
#include <filesystem>
#include <optional>
#include <string>

#include "results/run_results.hpp"

namespace litbench {

struct CacheKeyInputs {
    std::string vertex_source, fragment_source;
    std::string scene_text;  // the scene file's bytes
    std::string axes;        // the case id carries variant, scene and axis values
    int width = 0, height = 0;
    std::string device;      // GL renderer and version
    std::string settings;    // harness settings that shape the numbers
    std::string litbench;    // the measuring code: version and commit (build_info)
};

std::string cache_key(const CacheKeyInputs& inputs);

class ResultCache {
public:
    explicit ResultCache(std::filesystem::path folder) : folder_(std::move(folder)) {}

    std::optional<CaseResult> find(const std::string& key) const;
    void store(const std::string& key, const CaseResult& result) const;

private:
    std::filesystem::path folder_;
};

}  // namespace litbench
