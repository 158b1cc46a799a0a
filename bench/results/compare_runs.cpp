#include "results/compare_runs.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include <fmt/core.h>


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

Verdict judge(const Ratio& ratio, const CompareSettings& s) {
    const bool significant = ratio.ci.low > 1 || ratio.ci.high < 1;
    if (significant && ratio.value > 1 + s.effect_floor) return Verdict::slower;
    if (significant && ratio.value < 1 - s.effect_floor) return Verdict::faster;
    return equivalent(ratio, s.effect_floor) ? Verdict::same : Verdict::unsure;
}

bool equivalent(const Ratio& ratio, double margin) {
    if (!std::isfinite(ratio.log_se) || ratio.value <= 0) return false;
    const Interval ci = interval_at(ratio, 1 - 2 * equivalence_alpha);
    return ci.low >= 1 - margin && ci.high <= 1 + margin;
}

namespace {

struct RunView {
    const RunResults* run;
    std::map<std::string, const CaseResult*> by_id;
    std::map<std::string, std::vector<const CaseResult*>> by_group;
    explicit RunView(const RunResults& r) : run(&r) {
        for (const auto& c : r.cases) by_id[c.id] = &c, by_group[c.group].push_back(&c);
    }
    const CaseResult* find(const std::string& id) const {
        const auto it = by_id.find(id);
        return it == by_id.end() ? nullptr : it->second;
    }
};



bool baseline_unchanged(const CaseResult& b, const CaseResult& a, const RunView& before, const RunView& after) {
    if (a.id == a.baseline || a.baseline != b.baseline || a.ratio_blocks.empty() || b.ratio_blocks.empty()) return false;
    const CaseResult* base_before = before.find(b.baseline);
    const CaseResult* base_after = after.find(a.baseline);
    return base_before && base_after && !base_before->source_hash.empty() && base_before->source_hash == base_after->source_hash;
}

// Two runs' times of a case compare only when measured the same way: the
// same clock (a GPU timer and the wall clock differ by the glFinish round
// trip and by what the timer covers), the same draws per frame (more draws
// spread the submission thinner) and the same batch size.
std::string measured_differently(const CaseResult& b, const CaseResult& a) {
    if (b.clock != a.clock) return fmt::format("clock {} vs {}", to_string(b.clock), to_string(a.clock));
    if (b.draws_per_frame != a.draws_per_frame) return fmt::format("{} vs {} draws per frame", b.draws_per_frame, a.draws_per_frame);
    if (b.frames_per_sample != a.frames_per_sample) return fmt::format("batched {} vs {} frames per sample", b.frames_per_sample, a.frames_per_sample);
    return {};
}

// Where a member's block ratios to the baseline can be divided by c's: the
// same rounds (block_ratio takes each block's faster frame, so the baseline
// cancels exactly).
bool paired_with(const CaseResult& c, const CaseResult& member) {
    return !member.ratio_blocks.empty() && member.block_visits == c.block_visits &&
           (c.id == c.baseline || c.ratio_blocks.size() == member.ratio_blocks.size());
}

// The same member of c's group in each run, on the sibling basis.
struct Sibling {
    const CaseResult *before = nullptr, *after = nullptr;
};

// A member of c's group other than c and the baseline whose GLSL both runs
// share, paired with c in both: of those, the one whose ratio to the baseline
// is nearest c's, since shaders of like cost move most alike with the machine.
Sibling sibling_of(const CaseResult& b, const CaseResult& a, const RunView& before, const RunView& after) {
    Sibling best;
    const auto group = before.by_group.find(b.group);
    if (group == before.by_group.end()) return best;
    const double own = b.id == b.baseline ? 1.0 : b.ratio;
    for (const CaseResult* m : group->second) {
        const CaseResult* later = after.find(m->id);
        if (m->id == b.id || m->id == m->baseline || !later || m->source_hash.empty() || later->source_hash != m->source_hash) continue;
        if (!paired_with(b, *m) || !paired_with(a, *later) || m->ratio <= 0 || own <= 0) continue;
        if (!best.before || std::abs(std::log(m->ratio / own)) < std::abs(std::log(best.before->ratio / own))) best = {m, later};
    }
    return best;
}

struct Footing {
    Basis basis;
    Sibling sibling;  // on the sibling basis
};

Footing footing_of(const CaseResult& b, const CaseResult& a, const RunView& before, const RunView& after, bool anchors_match) {
    if (baseline_unchanged(b, a, before, after)) return {Basis::baseline};
    if (const Sibling sibling = sibling_of(b, a, before, after); sibling.before) return {Basis::sibling, sibling};
    if (anchors_match && !a.anchor_blocks.empty() && !b.anchor_blocks.empty()) return {Basis::anchor};
    return {Basis::time};
}

// c's block ratios to `member` of its group (the baseline's ratio to itself is 1), split by visit.
Clusters sibling_series(const CaseResult& c, const CaseResult& member) {
    std::vector<double> values;
    for (std::size_t i = 0; i < member.ratio_blocks.size(); ++i)
        values.push_back((c.id == c.baseline ? 1.0 : c.ratio_blocks[i]) / member.ratio_blocks[i]);
    return split_by_cluster(values, c.block_visits);
}

// The floor of a verdict on the anchor or on time: the history's spread of
// the case where it has one, else the fixed machine floor.
CompareSettings on_basis(const CompareSettings& settings, const BenchmarkComparison& cmp) {
    CompareSettings out = settings;
    if (cmp.basis == Basis::baseline || cmp.basis == Basis::sibling) return out;
    const auto& floors = cmp.basis == Basis::anchor ? settings.history.anchor_floor : settings.history.time_floor;
    const auto floor = floors.find(cmp.id);
    out.effect_floor = std::max(settings.effect_floor, floor == floors.end() ? settings.machine_floor : floor->second);
    return out;
}

// A run that found its own machine state differing from its history (the
// history's verdict in its context: history/run_spread.hpp), or "".
std::string recorded_state(const RunResults& r, const char* which) {
    const nlohmann::json state = recorded_machine_state(r.context);
    if (!state.value("differs", false)) return "";
    return fmt::format("machine event: the {} run's machine state differed from its history ({}); each case moves with the machine "
                       "by its own amount",
                       which, state.value("line", ""));
}

// The anchor's time after over before; none where the two runs' anchors are
// not one workload or a run has none.
std::optional<double> anchor_moved(const RunComparison& cmp) {
    if (!cmp.anchors_match || cmp.anchor_before_ns <= 0 || cmp.anchor_after_ns <= 0) return std::nullopt;
    return cmp.anchor_after_ns / cmp.anchor_before_ns;
}

std::string machine_event(const RunComparison& cmp, const HistorySpreads& history) {
    const std::optional<double> moved = anchor_moved(cmp);
    if (history.machine_threshold <= 0 || !moved || std::abs(std::log(*moved)) <= history.machine_threshold) return "";
    return fmt::format("machine event: the anchor took x{:.3f} the time in the after run, beyond the {:.1f}% its {} runs in the history "
                       "move; each case moves with the machine by its own amount",
                       *moved, 100 * std::expm1(history.machine_threshold), history.machine_runs);
}

// With no history of the machine, anchors further apart than the machine
// floor. Measured: a CPU-bound process beside one of two runs of one build
// (anchor x1.8, 2-core llvmpipe) moved per-vertex against per-fragment
// shading 8% on the ratio to the baseline, far outside either run's
// interval, and the gate failed.
std::string machine_warning(const RunComparison& cmp, const CompareSettings& settings) {
    const std::optional<double> moved = anchor_moved(cmp);
    if (settings.history.machine_threshold > 0 || !cmp.machine_event.empty() || !moved ||
        std::abs(std::log(*moved)) <= std::log1p(settings.machine_floor))
        return "";
    return fmt::format("machine: x{:.3f} is beyond the {:.0f}% machine floor, and no history of this machine says whether that is its "
                       "usual drift or a machine event, which moves shaders of unlike cost apart (per-vertex against per-fragment 8% "
                       "at x1.8 on llvmpipe): a verdict between them may be the machine's; compare with a history of 3 or more runs "
                       "of this device (--history) to tell them apart",
                       *moved, 100 * settings.machine_floor);
}

constexpr double family_alpha = 0.05;

struct SeriesPair {
    Clusters after, before;
};

// Holm's step-down over every compared case: the i-th smallest p-value
// (from 0) holds at alpha / (m - i), and the first that fails ends it. Only
// FASTER and SLOWER cases can hold; stepping over the others only makes the
// steps stricter. The p-values come from the same t model as the intervals.
void hold_family_wise(std::vector<BenchmarkComparison>& cases, const std::vector<SeriesPair>& series) {
    std::vector<std::size_t> called;
    for (std::size_t i = 0; i < cases.size(); ++i)
        if (cases[i].verdict == Verdict::faster || cases[i].verdict == Verdict::slower) called.push_back(i);
    const double m = static_cast<double>(cases.size());
    for (const std::size_t i : called) cases[i].family_p = clustered_ratio_p_value(series[i].after, series[i].before);
    std::ranges::sort(called, {}, [&](std::size_t i) { return cases[i].family_p; });
    for (std::size_t step = 0; step < called.size(); ++step) {
        BenchmarkComparison& c = cases[called[step]];
        if (c.family_p > family_alpha / (m - static_cast<double>(step))) break;
        c.holds = true;
    }
}

}  // namespace

Clusters series(const CaseResult& c, Basis basis) {
    assert(basis != Basis::sibling);
    const auto& values = basis == Basis::baseline ? c.ratio_blocks : basis == Basis::anchor ? c.anchor_blocks : c.samples_ns;
    const auto& visits = basis == Basis::time ? c.sample_visits : c.block_visits;
    if (visits.size() != values.size()) return {values};
    return split_by_cluster(values, visits);
}

const char* to_string(Basis basis) {
    switch (basis) {
        case Basis::baseline: return "baseline";
        case Basis::sibling: return "sibling";
        case Basis::anchor: return "anchor";
        case Basis::time: return "time";
    }
    return "?";
}

std::vector<RunDifference> run_differences(const RunResults& before, const RunResults& after) {
    std::vector<RunDifference> out;
    const auto differ = [&](const std::string& what, const nlohmann::json& a, const nlohmann::json& b) {
        if (!a.is_null() && !b.is_null() && a != b)
            out.push_back({what, a.is_string() ? a.get<std::string>() : a.dump(), b.is_string() ? b.get<std::string>() : b.dump()});
    };
    const RunContext &a = before.context, &b = after.context;
    const auto text = [](const std::string& s) { return s.empty() ? nlohmann::json() : nlohmann::json(s); };
    for (const auto& [key, member] : {std::pair{"size", &RunContext::size}, {"gl_renderer", &RunContext::gl_renderer}, {"driver", &RunContext::driver}})
        differ(key, text(a.*member), text(b.*member));
    for (const auto& [scene, hash] : a.scene_files)
        if (const auto other = b.scene_files.find(scene); other != b.scene_files.end()) differ("scene file " + scene, hash, other->second);
    nlohmann::json a_settings = judging_settings(a), b_settings = judging_settings(b);
    a_settings.erase("size");  // compared above
    if (a.settings && b.settings)
        for (const auto& [key, value] : a_settings.items())
            if (b_settings.contains(key)) differ("setting " + key, value, b_settings[key]);
    return out;
}

RunComparison compare_runs(const RunResults& before, const RunResults& after, const CompareSettings& settings) {
    const RunView earlier(before), later(after);
    RunComparison out;
    std::vector<SeriesPair> calls;  // each common case's series, after and before
    out.anchor_before_ns = anchor_median_ns(before.context);
    out.anchor_after_ns = anchor_median_ns(after.context);
    out.anchors_match = before.context.anchor && after.context.anchor && !before.context.anchor->hash.empty() &&
                        before.context.anchor->hash == after.context.anchor->hash;
    out.machine_event = machine_event(out, settings.history);
    for (const auto& [run, which] : {std::pair{&after, "after"}, std::pair{&before, "before"}})
        if (out.machine_event.empty()) out.machine_event = recorded_state(*run, which);
    out.machine_warning = machine_warning(out, settings);
    for (const auto& c : after.cases) {
        const CaseResult* b = earlier.find(c.id);
        if (!b) {
            out.only_after.push_back(c.id);
            continue;
        }
        BenchmarkComparison cmp{.id = c.id, .before_ns = b->median_ns, .after_ns = c.median_ns};
        const auto [basis, sibling] = footing_of(*b, c, earlier, later, out.anchors_match);
        cmp.basis = basis;
        if (sibling.before) cmp.reference = sibling.before->id;
        Clusters a_series = sibling.after ? sibling_series(c, *sibling.after) : series(c, cmp.basis);
        Clusters b_series = sibling.before ? sibling_series(*b, *sibling.before) : series(*b, cmp.basis);
        cmp.ratio = clustered_median_ratio(a_series, b_series);
        cmp.test = mann_whitney_u(pooled(a_series), pooled(b_series));
        const CompareSettings judged = on_basis(settings, cmp);
        cmp.margin = judged.effect_floor;
        cmp.verdict = judge(cmp.ratio, judged);
        if (!out.machine_event.empty() && (cmp.verdict == Verdict::faster || cmp.verdict == Verdict::slower)) {
            cmp.caveat = out.machine_event;
            cmp.verdict = Verdict::unsure;
        }
        if (const std::string differs = measured_differently(*b, c); !differs.empty()) {
            cmp.caveat = differs;
            cmp.verdict = Verdict::unsure;
        }
        out.common.push_back(cmp);
        calls.push_back({std::move(a_series), std::move(b_series)});
    }
    for (const auto& c : before.cases)
        if (!later.find(c.id)) out.only_before.push_back(c.id);
    hold_family_wise(out.common, calls);
    return out;
}

bool gate_fails(const RunComparison& cmp, Gate gate) {
    return std::ranges::any_of(cmp.common, [&](const BenchmarkComparison& c) {
        return c.verdict == Verdict::slower && (gate == Gate::case_by_case || c.holds);
    });
}

}  // namespace litbench
