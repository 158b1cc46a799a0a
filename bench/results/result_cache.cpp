#include "results/result_cache.hpp"

#include <fstream>

#include <fmt/core.h>

#include "core/atomic_file.hpp"
#include "core/hash.hpp"

namespace litbench {

std::string cache_key(const CacheKeyInputs& in) {
    // Fields joined with a separator no input contains, so no two input sets collide by concatenation.
    const std::string all = fmt::format("{}\x1f{}\x1f{}\x1f{}\x1f{}x{}\x1f{}\x1f{}\x1f{}", in.vertex_source, in.fragment_source,
                                        in.scene_text, in.axes, in.width, in.height, in.device, in.settings, in.litbench);
    return fmt::format("{:016x}", fnv1a_64(all));
}

std::optional<CaseResult> ResultCache::find(const std::string& key) const {
    const auto file = folder_ / (key + ".json");
    if (!std::filesystem::exists(file)) return std::nullopt;
    try {
        RunResults r = read_results(file);
        if (r.cases.size() != 1) return std::nullopt;
        return r.cases.front();
    } catch (const std::exception&) {
        return std::nullopt;  // a damaged entry is measured again, and overwritten
    }
}

void ResultCache::store(const std::string& key, const CaseResult& result) const {
    RunResults one;
    one.cases.push_back(result);
    const std::string text = to_json(one).dump();
    write_atomically(folder_ / (key + ".json"), [&](const std::filesystem::path& temporary) {
        std::ofstream(temporary) << text;
    });
}

}  // namespace litbench
