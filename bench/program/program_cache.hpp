#pragma once
// Programs compiled once per distinct assembled source: a sweep draws the same
// variant at many sizes, tessellations and light counts (LIGHT_COUNT is a
// define, so light counts do compile apart), and compiling is the largest
// cost after drawing on a software rasteriser.
#include <map>
#include <memory>
#include <string>

#include "program/program.hpp"

namespace litbench {

class ProgramCache {
public:
    std::shared_ptr<const ShaderProgram> get(const ProgramSources& sources);
    std::size_t compiled() const { return compiled_; }
    std::size_t reused() const { return reused_; }

private:
    std::map<std::string, std::shared_ptr<const ShaderProgram>> programs_;
    std::size_t compiled_ = 0, reused_ = 0;
};

}  // namespace litbench
