#include "results/recommend_rows.hpp"

#include <algorithm>
#include <cmath>
#include <ranges>
#include <set>

#include <fmt/format.h>

#include "results/stress_results.hpp"
#include "results/sweep_order.hpp"

namespace litbench {
namespace {

bool groups_in_order(const GroupAnswer& a, const GroupAnswer& b) { return place_less(a.scene, a.axes, b.scene, b.axes); }

std::string group_place(const GroupAnswer& g) {
    std::string text = g.scene;
    for (const auto& [axis, value] : g.axes) text += fmt::format(", {}={}", axis, value);
    return text;
}

// "lightfield, lights=8, 32, 64", "gouraud and perfragment, size=400x300,
// 800x600, tessellation=8, 16, 32": the scenes and each axis's values, when
// the groups are every combination of them (axes with one value first);
// else, and for scenes without axes, each group's place. (One line of the findings table, which must fit
// the report's first screen.)
std::string place_of(const std::vector<const GroupAnswer*>& groups) {
    std::vector<std::string> scenes;
    std::map<std::string, std::vector<std::string>> values;  // by axis, in sweep order
    std::set<std::pair<std::string, std::map<std::string, std::string>>> places;
    bool same_axes = true;
    for (const GroupAnswer* g : groups) {
        if (std::ranges::find(scenes, g->scene) == scenes.end()) scenes.push_back(g->scene);
        same_axes = same_axes && std::ranges::equal(g->axes | std::views::keys, groups.front()->axes | std::views::keys);
        for (const auto& [axis, value] : g->axes)
            if (std::ranges::find(values[axis], value) == values[axis].end()) values[axis].push_back(value);
        places.insert({g->scene, g->axes});
    }
    std::size_t combinations = scenes.size();
    for (auto& [axis, axis_values] : values) {
        std::ranges::sort(axis_values, axis_value_less);
        combinations *= axis_values.size();
    }
    if (!same_axes || combinations != places.size() || (values.empty() && scenes.size() > 1)) {
        std::vector<std::string> each;
        for (const GroupAnswer* g : groups) each.push_back(group_place(*g));
        return fmt::format("{}", fmt::join(each, "; "));
    }
    std::string text = fmt::format("{}", fmt::join(scenes, " and "));
    for (const bool varying : {false, true})
        for (const auto& [axis, axis_values] : values)
            if ((axis_values.size() > 1) == varying) text += fmt::format(", {}={}", axis, fmt::join(axis_values, ", "));
    return text;
}

std::string recommended_of(const GroupAnswer& g) { return g.recommended ? g.recommended->c->variant : ""; }

// The allowed members SAME as `against` over the row's groups, and the widest
// of their equivalence intervals: the one the claim rests on.
void add_equivalences(const std::vector<const GroupAnswer*>& run, Finding& f) {
    double widest = -1;  // log distance of the farthest end from 1
    for (const GroupAnswer* g : run) {
        for (const Member& m : g->same) {
            if (std::ranges::find(f.same_as, m.c->variant) == f.same_as.end()) f.same_as.push_back(m.c->variant);
            const double confidence = equivalence_confidence(g->compared);
            const Interval ci = interval_at(m.judged, confidence);
            if (const double reach = std::max(-std::log(ci.low), std::log(ci.high)); reach > widest)
                widest = reach, f.same_widest = m.c->variant, f.same_ratio = m.judged.value, f.same_low = ci.low, f.same_high = ci.high,
                f.same_confidence = confidence;
        }
        std::vector<std::string> differing;
        for (const Member& m : g->differing)
            differing.push_back(fmt::format("{} {} {:.3g} [{:.3g}, {:.3g}]", m.c->variant, to_string(*m.verdict), m.judged.value,
                                            m.judged.ci.low, m.judged.ci.high));
        if (f.differing.empty()) f.differing = fmt::format("{}", fmt::join(differing, ", "));
    }
}

struct Settling {
    const Member* member = nullptr;
    int visits = 0;   // 0: none would
    std::string why;  // where visits cannot settle it
};

Settling settling_of(const Member& m, const GroupAnswer& g, double floor) {
    const int visits = m.c->visits;
    if (m.judged_over_runs)
        return {&m, 0, fmt::format("is judged on its interval over {} runs, which more visits in one run cannot narrow", m.judged.df + 1)};
    if (visits < 2) return {&m, 0, "was measured in one visit: its spread over visits is unknown"};
    if (!std::isfinite(m.judged.log_se)) return {&m, 0, "has no spread recorded to estimate from (older results)"};
    const int needed = visits_to_settle(m.judged, visits, floor, g.confidence, equivalence_confidence(g.compared));
    if (needed == 0)
        return {&m, 0, fmt::format("is too close to the {:.3g}% floor to settle by visits at its spread over visits ({:.2g}%): {} would not",
                                   100 * floor, 100 * m.judged.log_se * std::sqrt(visits), max_settle_visits)};
    return {&m, needed, ""};
}

// What would settle an UNSURE row: the visits at which its least settled
// member would be decided, what they cost and the command that measures them.
void add_settling(const std::vector<const GroupAnswer*>& run, Finding& f, const RunContext& context, const std::string& baseline) {
    if (run.front()->verdict != Verdict::unsure) return;
    std::optional<Settling> worst;
    std::vector<std::string> variants, places;
    double visit_s = 0;
    for (const GroupAnswer* g : run) {
        std::vector<const Member*> unsure;  // the recommended one where it is UNSURE, else the others that are
        if (g->recommended->verdict == Verdict::unsure) unsure.push_back(&*g->recommended);
        for (const Member& m : g->differing)
            if (m.verdict == Verdict::unsure) unsure.push_back(&m);
        for (const Member* m : unsure) {
            const Settling s = settling_of(*m, *g, f.floor);
            if (!worst || (worst->visits > 0 && (s.visits == 0 || s.visits > worst->visits))) worst = s;
        }
        for (const std::string& v : g->variants)
            if (std::ranges::find(variants, v) == variants.end()) variants.push_back(v);
        places.push_back(g->group.substr(g->group.find('@') + 1));
        visit_s += g->visit_s;
    }
    if (!worst) return;
    f.settle_member = worst->member->c->variant, f.settle_visits = worst->visits;
    const int this_run = worst->member->c->visits;
    if (worst->visits > 0) {
        f.settle_s = worst->visits * visit_s;
        f.settle = fmt::format("about {} visits would settle {} (this run {}), about {:.0f} s of measuring", worst->visits, f.settle_member,
                               this_run, f.settle_s);
        f.settle_command = rerun_command(variants, places, worst->visits, context, baseline);
    } else {
        f.settle = fmt::format("{} {}", f.settle_member, worst->why);
        // One visit cannot show the spread between visits; three can.
        if (this_run < 2 && !worst->member->judged_over_runs) f.settle_command = rerun_command(variants, places, 3, context, baseline);
    }
}

Finding finding_of(const std::vector<const GroupAnswer*>& run, const RecommendInputs& in, const RunContext& context) {
    const GroupAnswer* shown = run.front();
    for (const GroupAnswer* g : run)
        if (g->recommended && g->recommended->ratio.value > shown->recommended->ratio.value) shown = g;
    Finding f{.family = shown->family, .where = place_of(run), .against = shown->against, .recommended = recommended_of(*shown),
              .why = shown->why, .shown_group = shown->group, .confidence = shown->confidence,
              .chosen_among = static_cast<int>(shown->compared), .floor = in.settings.effect_floor, .passed_over = shown->passed_over};
    for (const GroupAnswer* g : run) {
        f.groups.push_back(g->group);
        if (f.passed_over.empty()) f.passed_over = g->passed_over;
    }
    if (!shown->recommended) return f;
    const Member& m = *shown->recommended;
    f.ratio = m.ratio.value, f.ratio_low = m.ratio.ci.low, f.ratio_high = m.ratio.ci.high;
    f.verdict = shown->verdict ? to_string(*shown->verdict) : "-";
    const bool effect = shown->verdict == Verdict::faster || shown->verdict == Verdict::slower;
    f.near_floor = effect && std::abs(f.ratio - 1) <= 2 * f.floor;
    f.ratio_min = f.ratio_max = f.ratio;
    f.scored = scored(*m.c);
    if (m.c->across.runs > 0 && shown->against == m.c->baseline.substr(0, m.c->baseline.find('@'))) {
        f.across_runs = m.c->across.runs;
        f.across_ratio = m.c->across.ratio, f.across_low = m.c->across.low, f.across_high = m.c->across.high;
        f.in_machine_state = m.c->across.in_machine_state;
    }
    for (const GroupAnswer* g : run) {
        const Member& r = *g->recommended;
        f.ratio_min = std::min(f.ratio_min, r.ratio.value), f.ratio_max = std::max(f.ratio_max, r.ratio.value);
        if (r.c->reference)
            f.ref_p99_abs = std::max(f.ref_p99_abs, r.c->reference->p99_abs), f.ref_max_abs = std::max(f.ref_max_abs, r.c->reference->max_abs);
    }
    add_equivalences(run, f);
    add_settling(run, f, context, in.baseline_for(f.family));
    if (in.stress) {
        StressReport report;
        for (const StressScore& s : *in.stress)
            if (s.variant == f.recommended) report.scores.push_back(s);
        const auto summary = summarise_by_variant(report);
        f.stress = summary.empty() ? "not stressed" : to_string(summary.front().worst);
        if (!summary.empty() && severity(summary.front().worst) > severity(StressVerdict::robust)) f.stress_case = summary.front().worst_case;
    }
    return f;
}

}  // namespace

std::vector<Finding> rows_of_answers(std::map<std::string, std::vector<GroupAnswer>>& by_family, const RecommendInputs& in,
                                     const RunContext& context) {
    std::vector<Finding> findings;
    for (auto& [family, answers] : by_family) {
        std::ranges::sort(answers, groups_in_order);
        std::vector<const GroupAnswer*> run;  // consecutive groups with the same answer
        for (std::size_t i = 0; i <= answers.size(); ++i) {
            if (!run.empty() && (i == answers.size() || recommended_of(answers[i]) != recommended_of(*run.front()) ||
                                 answers[i].against != run.front()->against || answers[i].verdict != run.front()->verdict)) {
                findings.push_back(finding_of(run, in, context));
                run.clear();
            }
            if (i < answers.size()) run.push_back(&answers[i]);
        }
    }
    return findings;
}

}  // namespace litbench
