#pragma once
// What recommend() knows of each group (recommend.cpp), and the findings'
// rows made of them (recommend_rows.cpp): consecutive groups of a family with
// the same answer are one row.
#include <cstddef>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/recommend.hpp"

namespace litbench {

struct Member {
    const CaseResult* c;
    Ratio ratio;                     // to the member compared against, at the group's simultaneous confidence
    Ratio judged;                    // the one its verdict is on: that, or its interval over runs where wider
    bool judged_over_runs = false;
    std::optional<Verdict> verdict;  // on `judged`; none for the member compared against
    bool faster_alone = false;       // FASTER on its own 95% interval, as before the pick was corrected for
    std::string refusal;
};

struct GroupAnswer {
    std::string family, group, scene, against;
    std::map<std::string, std::string> axes;
    std::size_t compared = 0;  // members compared against `against`: the m the pick is corrected for
    double confidence = 0.95;  // simultaneous_confidence(compared)
    std::optional<Member> recommended;
    // The row's: the recommended's, or where `against` is the answer what the others are; none: "-".
    std::optional<Verdict> verdict;
    std::vector<Member> same, differing;  // where `against` is the answer: the allowed members SAME as it, and the others
    std::vector<std::string> variants;    // every member, for a command that measures the group again
    double visit_s = 0;                   // the group's measuring per visit, all members together
    std::string why, passed_over;
};

inline bool scored(const CaseResult& c) { return c.reference.has_value(); }

// Per family its groups' answers (sorted here into sweep order), one Finding
// per stretch with the same recommended member, `against` and verdict.
std::vector<Finding> rows_of_answers(std::map<std::string, std::vector<GroupAnswer>>& by_family, const RecommendInputs& in,
                                     const RunContext& context);

}  // namespace litbench
