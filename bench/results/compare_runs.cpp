#include "results/compare_runs.hpp"

#include <cmath>
#include <map>

namespace litbench {

const char* to_string(Verdict verdict) {
    switch (verdict) {
        case Verdict::same: return "SAME";
        case Verdict::faster: return "FASTER";
        case Verdict::slower: return "SLOWER";
        case Verdict::unsure: return "UNSURE";
    }
    return "?";
}

Verdict judge(const Ratio& ratio, const RankTest& test, const CompareSettings& s) {
    const bool excludes_one = ratio.ci.low > 1 || ratio.ci.high < 1;
    const bool significant = test.p_value < s.alpha && excludes_one;
    if (significant && ratio.value > 1 + s.effect_floor) return Verdict::slower;
    if (significant && ratio.value < 1 - s.effect_floor) return Verdict::faster;
    // SAME: the change is under the floor and the interval rules out twice the floor.
    const bool small = std::abs(ratio.value - 1) <= s.effect_floor;
    const bool tight = ratio.ci.low >= 1 - 2 * s.effect_floor && ratio.ci.high <= 1 + 2 * s.effect_floor;
    return small && tight ? Verdict::same : Verdict::unsure;
}

RunComparison compare_runs(const RunResults& before, const RunResults& after, const CompareSettings& settings) {
    std::map<std::string, const CaseResult*> earlier;
    for (const auto& c : before.cases) earlier[c.id] = &c;
    RunComparison out;
    for (const auto& c : after.cases) {
        const auto it = earlier.find(c.id);
        if (it == earlier.end()) {
            out.only_after.push_back(c.id);
            continue;
        }
        const CaseResult& b = *it->second;
        BenchmarkComparison cmp{c.id, b.median_ns, c.median_ns, median_ratio(c.samples_ns, b.samples_ns), mann_whitney_u(c.samples_ns, b.samples_ns)};
        cmp.verdict = judge(cmp.ratio, cmp.test, settings);
        out.common.push_back(cmp);
        earlier.erase(it);
    }
    for (const auto& [id, c] : earlier) out.only_before.push_back(id);
    return out;
}

}  // namespace litbench
