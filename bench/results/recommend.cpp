#include "results/recommend.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <ranges>
#include <set>

#include <fmt/format.h>

#include "results/stress_results.hpp"
#include "results/sweep_order.hpp"

namespace litbench {
namespace {

struct Edge {
    std::string a, b;
    RelationKind kind;
    double max_abs;
};

std::vector<Edge> relation_edges(const std::vector<VariantSpec>& variants) {
    std::vector<Edge> edges;
    for (const VariantSpec& v : variants)
        for (const Relation& r : v.relations) edges.push_back({v.id, r.other, r.kind, r.tolerance.max_abs});
    return edges;
}

// The declared image distance from `member` to `baseline`: the chain of
// identical or approximates relations (either direction) whose loosest
// max_abs is smallest; nothing when no chain exists or a must_differ links them.
struct Allowance {
    std::optional<double> max_abs;
    std::string refusal;
};

Allowance allowance(const std::vector<Edge>& edges, const std::string& member, const std::string& baseline) {
    if (member == baseline) return {0.0, ""};
    for (const Edge& e : edges)
        if (e.kind == RelationKind::must_differ && ((e.a == member && e.b == baseline) || (e.b == member && e.a == baseline)))
            return {std::nullopt, fmt::format("renders differently from {} by declaration (must_differ)", baseline)};
    std::map<std::string, double> loosest = {{member, 0.0}};
    for (bool changed = true; changed;) {  // Bellman-Ford on the bottleneck: a catalogue's family is a handful of edges
        changed = false;
        for (const Edge& e : edges) {
            if (e.kind == RelationKind::must_differ) continue;
            for (const auto& [from, to] : {std::pair{e.a, e.b}, std::pair{e.b, e.a}}) {
                const auto at = loosest.find(from);
                if (at == loosest.end()) continue;
                const double through = std::max(at->second, e.max_abs);
                const auto [it, inserted] = loosest.try_emplace(to, through);
                if (inserted || through < it->second) it->second = through, changed = true;
            }
        }
    }
    if (const auto it = loosest.find(baseline); it != loosest.end()) return {it->second, ""};
    return {std::nullopt, fmt::format("no declared relation to {}", baseline)};
}

bool scored(const CaseResult& c) { return c.ref_psnr_db != 0; }  // --no-reference leaves the error fields at zero

// Why `member` may not replace `base` (the group's baseline or --baseline), or "" when it may.
std::string accuracy_refusal(const std::vector<Edge>& edges, const CaseResult& member, const CaseResult& base) {
    const Allowance a = allowance(edges, member.variant, base.variant);
    if (!a.max_abs) return a.refusal;
    if (scored(member) && scored(base) && member.ref_max_abs > base.ref_max_abs + *a.max_abs)
        return fmt::format("max error {:.3g} is over the {:.3g} its relations to {} allow", member.ref_max_abs,
                           base.ref_max_abs + *a.max_abs, base.variant);
    return "";
}

std::map<std::string, StressVerdict> stress_of(const std::vector<StressScore>& scores, const std::string& variant) {
    std::map<std::string, StressVerdict> out;
    for (const StressScore& s : scores)
        if (s.variant == variant) out[s.stress_case] = s.verdict;
    return out;
}

std::string stress_refusal(const std::vector<StressScore>* scores, const std::string& member, const std::string& base) {
    if (!scores || member == base) return "";
    const auto of_base = stress_of(*scores, base);
    for (const auto& [stress_case, verdict] : stress_of(*scores, member)) {
        const auto b = of_base.find(stress_case);
        const StressVerdict base_verdict = b == of_base.end() ? StressVerdict::robust : b->second;
        if (severity(verdict) > std::max(severity(base_verdict), severity(StressVerdict::robust)))
            return fmt::format("{} at {} where {} is {}", to_string(verdict), stress_case, base, to_string(base_verdict));
    }
    return "";
}

struct Member {
    const CaseResult* c;
    Ratio ratio;                     // to the member compared against, at the group's simultaneous confidence
    std::optional<Verdict> verdict;  // on that ratio; none for the member compared against
    bool faster_alone = false;       // FASTER on its own 95% interval, as before the pick was corrected for
    std::string refusal;
};

struct GroupAnswer {
    std::string family, group, scene, against;
    std::map<std::string, std::string> axes;
    std::size_t compared = 0;  // members compared against `against`: the m the pick is corrected for
    double confidence = 0.95;  // simultaneous_confidence(compared)
    std::optional<Member> recommended;
    std::string why, passed_over;
};

const CaseResult* member_named(const std::vector<const CaseResult*>& group, const std::string& variant) {
    for (const CaseResult* c : group)
        if (c->variant == variant) return c;
    return nullptr;
}

// "b (0.8x) not recommended: <reason> (and 2 more)" for the fastest of
// `passed`, the others counted; "" when there are none.
std::string fastest_passed_line(const std::vector<const Member*>& passed, const std::function<std::string(const Member&)>& reason) {
    if (passed.empty()) return "";
    const Member* best = *std::ranges::min_element(passed, {}, [](const Member* m) { return m->ratio.value; });
    std::string line = fmt::format("{} ({:.3g}x) not recommended: {}", best->c->variant, best->ratio.value, reason(*best));
    if (passed.size() > 1) line += fmt::format(" (and {} more)", passed.size() - 1);
    return line;
}

// The faster members than the chosen one that are passed over for their image or stress.
std::string passed_over_line(const std::vector<Member>& members, const Member* chosen) {
    std::vector<const Member*> faster;
    for (const Member& m : members)
        if (!m.refusal.empty() && m.verdict == Verdict::faster && (!chosen || m.ratio.value < chosen->ratio.value)) faster.push_back(&m);
    return fastest_passed_line(faster, [](const Member& m) { return m.refusal; });
}

// The allowed members faster than the chosen one that are FASTER on their own
// 95% interval but not on the corrected one: the claims the correction withdrew.
std::string withdrawn_line(const std::vector<Member>& members, const Member* chosen, const GroupAnswer& g) {
    std::vector<const Member*> withdrawn;
    for (const Member& m : members)
        if (m.refusal.empty() && m.faster_alone && m.verdict != Verdict::faster && (!chosen || m.ratio.value < chosen->ratio.value))
            withdrawn.push_back(&m);
    return fastest_passed_line(withdrawn, [&](const Member&) {
        return fmt::format("FASTER on its own 95% interval, not at the {:.4g}% each that choosing among {} members needs",
                           100 * g.confidence, g.compared);
    });
}

// The interval a verdict uses: this run's, or the case's over earlier runs
// where that is wider (a run is one sample of the machine's state; its own
// interval cannot know how far the state moves the ratio). The one over runs
// is the history's 95% prediction interval, not corrected for the pick.
Ratio judged_ratio(const CaseResult& c, const CaseResult& against, const Ratio& this_run) {
    if (c.across.runs == 0 || against.id != c.baseline) return this_run;
    const bool wider = std::log(c.across.high / c.across.low) > std::log(this_run.ci.high / this_run.ci.low);
    return wider ? Ratio{c.across.ratio, {c.across.low, c.across.high}} : this_run;
}

// Every member's ratio to `against` at the group's simultaneous confidence,
// its verdicts (corrected and alone) and why it may not replace `against`.
std::vector<Member> judged_members(const std::vector<const CaseResult*>& group, const CaseResult& against, const GroupAnswer& g,
                                   const RecommendInputs& in, const std::vector<Edge>& edges) {
    std::vector<Member> members;
    for (const CaseResult* c : group) {
        Member m{.c = c, .ratio = c == &against ? Ratio{1, {1, 1}} : member_ratio(*c, against, g.confidence)};
        if (c != &against) {
            m.verdict = judge(judged_ratio(*c, against, m.ratio), in.settings);
            m.faster_alone = judge(judged_ratio(*c, against, member_ratio(*c, against)), in.settings) == Verdict::faster;
        }
        m.refusal = accuracy_refusal(edges, *c, against);
        if (m.refusal.empty()) m.refusal = stress_refusal(in.stress, c->variant, against.variant);
        members.push_back(m);
    }
    return members;
}

// The fastest allowed FASTER member, else `against` where it is allowed, else
// the fastest allowed member; null where none is allowed. Says why in g.why.
const Member* chosen_member(const std::vector<Member>& members, GroupAnswer& g) {
    std::vector<const Member*> allowed, faster;
    const Member* against = nullptr;
    for (const Member& m : members) {
        if (!m.verdict) against = &m;
        if (!m.refusal.empty()) continue;
        allowed.push_back(&m);
        if (m.verdict == Verdict::faster) faster.push_back(&m);
    }
    const auto by_ratio = [](const Member* m) { return m->ratio.value; };
    if (!faster.empty()) {
        g.why = fmt::format("the fastest of {} allowed members, FASTER than {}", allowed.size(), g.against);
        // Why its interval can be trusted although it was picked (recommend.hpp).
        if (g.compared > 1) g.why += fmt::format("; interval corrected for choosing among {} members ({:.4g}% each)", g.compared, 100 * g.confidence);
        return *std::ranges::min_element(faster, {}, by_ratio);
    }
    if (against->refusal.empty()) {
        g.why = fmt::format("no allowed member is FASTER than {}", g.against);
        return against;
    }
    if (allowed.empty()) return nullptr;
    g.why = fmt::format("the fastest allowed member; {} itself is not allowed", g.against);
    return *std::ranges::min_element(allowed, {}, by_ratio);
}

GroupAnswer answer_group(const std::vector<const CaseResult*>& group, const RecommendInputs& in, const std::vector<Edge>& edges) {
    const CaseResult& first = *group.front();
    const CaseResult* base = nullptr;
    for (const CaseResult* c : group)
        if (c->id == first.baseline) base = c;
    GroupAnswer g{.family = first.family, .group = first.group, .scene = first.scene, .axes = first.axes};
    if (!base) return g;  // a filtered or merged run without the baseline: no ratio means anything
    const auto chosen_baseline = in.baselines.find(first.family);
    const CaseResult* against = chosen_baseline == in.baselines.end() ? nullptr : member_named(group, chosen_baseline->second);
    if (!against) against = base;
    g.against = against->variant;
    // Judged together so that picking the fastest cannot break the picked one's interval (recommend.hpp).
    g.compared = group.size() - 1;
    g.confidence = simultaneous_confidence(g.compared);
    const std::vector<Member> members = judged_members(group, *against, g, in, edges);
    const Member* chosen = chosen_member(members, g);
    if (chosen) g.recommended = *chosen;
    if (const std::string withdrawn = withdrawn_line(members, chosen, g); !withdrawn.empty()) g.why += "; " + withdrawn;
    // A group that never scaled with its work measured submission, not shading (run/group_results.cpp).
    if (std::ranges::any_of(group, [](const CaseResult* c) { return c->cpu_bound; }))
        g.why += "; fixed costs dominate (submission-bound): variants look alike by construction";
    g.passed_over = passed_over_line(members, chosen);
    return g;
}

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

Finding finding_of(const std::vector<const GroupAnswer*>& run, const RecommendInputs& in) {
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
    f.verdict = m.verdict ? to_string(*m.verdict) : "-";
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
        f.ref_p99_abs = std::max(f.ref_p99_abs, r.c->ref_p99_abs), f.ref_max_abs = std::max(f.ref_max_abs, r.c->ref_max_abs);
    }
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

double simultaneous_confidence(std::size_t compared) { return 1 - 0.05 / static_cast<double>(std::max<std::size_t>(compared, 1)); }

Ratio member_ratio(const CaseResult& a, const CaseResult& b, double confidence) {
    if (b.id == a.baseline) {
        // The run's own ratio, which its group's table shows, with the run's
        // interval or one at `confidence` from the same blocks.
        const Ratio stored{a.ratio, {a.ratio_low, a.ratio_high}, a.ratio_log_se, a.ratio_df};
        if (confidence == 0.95) return stored;
        if (a.ratio_blocks.empty()) return std::isfinite(a.ratio_log_se) ? Ratio{a.ratio, interval_at(stored, confidence), a.ratio_log_se, a.ratio_df}
                                                                          : Ratio{a.ratio, {0, INFINITY}};
        Ratio out = clustered_median(series(a, Basis::baseline), confidence);
        out.value = a.ratio;
        return out;
    }
    // The baseline's own blocks are all 1: its time over itself.
    const auto blocks = [](const CaseResult& c, const CaseResult& other) {
        if (c.id != other.baseline || !c.ratio_blocks.empty()) return series(c, Basis::baseline);
        Clusters ones = series(other, Basis::baseline);
        for (auto& cluster : ones) std::ranges::fill(cluster, 1.0);
        return ones;
    };
    const Clusters x = blocks(a, b), y = blocks(b, a);
    // Results from before paired blocks: a ratio of ratios, no interval.
    if (pooled(x).empty() || pooled(y).empty()) return {a.ratio / b.ratio, {0, INFINITY}};
    const bool paired = std::ranges::equal(x, y, {}, &std::vector<double>::size, &std::vector<double>::size);
    if (!paired) return clustered_median_ratio(x, y, confidence);
    Clusters quotient = x;
    for (std::size_t k = 0; k < x.size(); ++k)
        for (std::size_t i = 0; i < x[k].size(); ++i) quotient[k][i] = x[k][i] / y[k][i];
    return clustered_median(quotient, confidence);
}

std::vector<Finding> recommend(const RunResults& results, const RecommendInputs& in) {
    static const std::vector<VariantSpec> no_variants;
    const std::vector<Edge> edges = relation_edges(in.variants ? *in.variants : no_variants);
    std::map<std::string, std::vector<const CaseResult*>> groups;
    for (const CaseResult& c : results.cases)
        if (!c.aa_copy) groups[c.group].push_back(&c);
    std::map<std::string, std::vector<GroupAnswer>> by_family;
    for (const auto& [name, members] : groups) by_family[members.front()->family].push_back(answer_group(members, in, edges));
    std::vector<Finding> findings;
    for (auto& [family, answers] : by_family) {
        std::ranges::sort(answers, groups_in_order);
        std::vector<const GroupAnswer*> run;  // consecutive groups with the same answer
        for (std::size_t i = 0; i <= answers.size(); ++i) {
            if (!run.empty() && (i == answers.size() || recommended_of(answers[i]) != recommended_of(*run.front()) ||
                                 answers[i].against != run.front()->against)) {
                findings.push_back(finding_of(run, in));
                run.clear();
            }
            if (i < answers.size()) run.push_back(&answers[i]);
        }
    }
    return findings;
}

std::vector<Finding> recommend_in_folder(const std::filesystem::path& folder, const RunResults& results, RecommendInputs inputs) {
    const std::filesystem::path stress_json = folder / "stress.json";
    if (!std::filesystem::exists(stress_json)) return recommend(results, inputs);
    const std::vector<StressScore> scores = read_stress_scores(stress_json);
    inputs.stress = &scores;
    return recommend(results, inputs);
}

}  // namespace litbench
