#pragma once
// The sweep runner's groups, shared by its two files: sweep_runner.cpp plans
// and visits them, group_results.cpp turns a finished one into results.
#include <memory>
#include <string>
#include <vector>

#include "draw/render_case.hpp"
#include "measure/case_work.hpp"
#include "measure/group_sampler.hpp"
#include "run/sweep_runner.hpp"

namespace litbench {

struct GroupMember {
    SweepCase sweep_case;  // a copy: the A/A copy is in no sweep
    std::unique_ptr<PreparedCase> prepared;
    std::unique_ptr<CaseRenderer> renderer;  // this visit's
    std::string key;
    double compile_s = 0;
    bool aa_copy = false;
};

struct SweepRunner::Group {
    std::string id;
    std::vector<GroupMember> members;
    std::size_t baseline = 0;
    GroupPlan plan;  // its clock and draws per frame, decided on its first visit
    CaseBuffers buffers;                   // this visit's, shared by every member
    std::vector<std::string> padding;      // this visit's, between its allocations
    std::unique_ptr<GroupSampler> sampler;
};

// The hash of a program's GLSL: an A/A copy's equals its baseline's.
std::string source_hash(const ProgramSources& sources);

}  // namespace litbench
