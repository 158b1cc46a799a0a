#include "program/program_cache.hpp"

namespace litbench {

std::shared_ptr<const ShaderProgram> ProgramCache::get(const ProgramSources& sources) {
    const std::string key = sources.vertex.text + '\0' + sources.fragment.text;
    if (const auto it = programs_.find(key); it != programs_.end()) {
        ++reused_;
        return it->second;
    }
    ++compiled_;
    return programs_.emplace(key, std::make_shared<const ShaderProgram>(sources)).first->second;
}

}  // namespace litbench
