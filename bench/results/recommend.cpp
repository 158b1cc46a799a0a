#include "results/recommend.hpp"

#include "results/recommend_rows.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <ranges>
#include <set>

#include <fmt/format.h>

#include "measure/student_t.hpp"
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


// Why `member` may not replace `base` (the group's baseline or --baseline), or "" when it may.
std::string accuracy_refusal(const std::vector<Edge>& edges, const CaseResult& member, const CaseResult& base) {
    const Allowance a = allowance(edges, member.variant, base.variant);
    if (!a.max_abs) return a.refusal;
    if (scored(member) && scored(base) && member.reference->max_abs > base.reference->max_abs + *a.max_abs)
        return fmt::format("max error {:.3g} is over the {:.3g} its relations to {} allow", member.reference->max_abs,
                           base.reference->max_abs + *a.max_abs, base.variant);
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
// is the history's 95% prediction interval, not corrected for the pick:
// t(runs - 1) x s x sqrt(1 + 1/runs) about the mean log ratio
// (history/run_spread.cpp), so its log_se is its log half-width over
// t(runs - 1), with runs - 1 degrees of freedom, and an equivalence test can
// ask it for SAME as it asks this run's.
std::optional<Ratio> ratio_over_runs(const CaseResult& c, const CaseResult& against, const Ratio& this_run) {
    if (c.across.runs == 0 || against.id != c.baseline) return std::nullopt;
    const double log_half = std::log(c.across.high / c.across.low) / 2;
    if (log_half <= std::log(this_run.ci.high / this_run.ci.low) / 2) return std::nullopt;
    const double df = c.across.runs - 1;
    return Ratio{c.across.ratio, {c.across.low, c.across.high}, log_half / student_t_quantile(0.95, df), df};
}

// judge()'s SAME is the two one-sided tests at 5% a side. A group's members
// are judged together, so each is tested at 5%/m a side (Bonferroni, as the
// pick): every SAME of a group holds at once.
Verdict group_verdict(const Ratio& r, const GroupAnswer& g, const CompareSettings& s) {
    const Verdict v = judge(r, s);
    if (v != Verdict::same) return v;
    const Interval ci = interval_at(r, equivalence_confidence(g.compared));
    return ci.low >= 1 - s.effect_floor && ci.high <= 1 + s.effect_floor ? v : Verdict::unsure;
}

// Every member's ratio to `against` at the group's simultaneous confidence,
// its verdicts (corrected and alone) and why it may not replace `against`.
std::vector<Member> judged_members(const std::vector<const CaseResult*>& group, const CaseResult& against, const GroupAnswer& g,
                                   const RecommendInputs& in, const std::vector<Edge>& edges) {
    std::vector<Member> members;
    for (const CaseResult* c : group) {
        Member m{.c = c, .ratio = c == &against ? Ratio{1, {1, 1}} : member_ratio(*c, against, g.confidence)};
        m.judged = m.ratio;
        if (c != &against) {
            const std::optional<Ratio> over_runs = ratio_over_runs(*c, against, m.ratio);
            m.judged = over_runs.value_or(m.ratio), m.judged_over_runs = over_runs.has_value();
            m.verdict = group_verdict(m.judged, g, in.settings);
            // At m = 1 the corrected interval is the plain 95% one.
            const Ratio alone = g.compared > 1 ? member_ratio(*c, against) : m.ratio;
            m.faster_alone = judge(ratio_over_runs(*c, against, alone).value_or(alone), in.settings) == Verdict::faster;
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

// The row's verdict: the recommended member's, or where `against` is the
// answer, what the allowed others are: SAME where they all are, UNSURE where
// any is (a member that may yet be FASTER), else "-".
void describe_answer(const std::vector<Member>& members, const Member* chosen, GroupAnswer& g) {
    if (!chosen) return;
    if (chosen->verdict) {
        g.verdict = chosen->verdict;
        return;
    }
    for (const Member& m : members)
        if (m.verdict && m.refusal.empty()) (m.verdict == Verdict::same ? g.same : g.differing).push_back(m);
    const bool unsure = std::ranges::any_of(g.differing, [](const Member& m) { return m.verdict == Verdict::unsure; });
    if (unsure) g.verdict = Verdict::unsure;
    else if (!g.same.empty()) g.verdict = Verdict::same;
}

GroupAnswer answer_group(const std::vector<const CaseResult*>& group, const RecommendInputs& in, const std::vector<Edge>& edges) {
    const CaseResult& first = *group.front();
    const CaseResult* base = nullptr;
    for (const CaseResult* c : group)
        if (c->id == first.baseline) base = c;
    GroupAnswer g{.family = first.family, .group = first.group, .scene = first.scene, .axes = first.axes};
    if (!base) return g;  // a filtered or merged run without the baseline: no ratio means anything
    const std::string requested = in.baseline_for(first.family);
    const CaseResult* against = requested.empty() ? nullptr : member_named(group, requested);
    if (!against) against = base;
    g.against = against->variant;
    // Judged together so that picking the fastest cannot break the picked one's interval (recommend.hpp).
    g.compared = group.size() - 1;
    g.confidence = simultaneous_confidence(g.compared);
    const std::vector<Member> members = judged_members(group, *against, g, in, edges);
    const Member* chosen = chosen_member(members, g);
    if (chosen) g.recommended = *chosen;
    describe_answer(members, chosen, g);
    if (const std::string withdrawn = withdrawn_line(members, chosen, g); !withdrawn.empty()) g.why += "; " + withdrawn;
    // A group that never scaled with its work measured submission, not shading (run/group_results.cpp).
    if (std::ranges::any_of(group, [](const CaseResult* c) { return c->cpu_bound; }))
        g.why += "; fixed costs dominate (submission-bound): variants look alike by construction";
    g.passed_over = passed_over_line(members, chosen);
    for (const CaseResult* c : group) g.variants.push_back(c->variant), g.visit_s += c->measuring_s / std::max(c->visits, 1);
    return g;
}

}  // namespace

double simultaneous_confidence(std::size_t compared) { return 1 - 0.05 / static_cast<double>(std::max<std::size_t>(compared, 1)); }

double equivalence_confidence(std::size_t compared) {
    return 1 - 2 * equivalence_alpha / static_cast<double>(std::max<std::size_t>(compared, 1));
}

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

std::string RecommendInputs::baseline_for(const std::string& family) const {
    const auto chosen = baselines.find(family);
    return chosen == baselines.end() ? "" : chosen->second;
}

std::vector<Finding> recommend(const RunResults& results, const RecommendInputs& in) {
    static const std::vector<VariantSpec> no_variants;
    const std::vector<Edge> edges = relation_edges(in.variants ? *in.variants : no_variants);
    std::map<std::string, std::vector<const CaseResult*>> groups;
    for (const CaseResult& c : results.cases)
        if (!c.aa_copy) groups[c.group].push_back(&c);
    std::map<std::string, std::vector<GroupAnswer>> by_family;
    for (const auto& [name, members] : groups) by_family[members.front()->family].push_back(answer_group(members, in, edges));
    return rows_of_answers(by_family, in, results.context);
}

std::vector<Finding> recommend_in_folder(const std::filesystem::path& folder, const RunResults& results, RecommendInputs inputs) {
    const std::filesystem::path stress_json = folder / "stress.json";
    if (!std::filesystem::exists(stress_json)) return recommend(results, inputs);
    const std::vector<StressScore> scores = read_stress_scores(stress_json);
    inputs.stress = &scores;
    return recommend(results, inputs);
}

}  // namespace litbench
