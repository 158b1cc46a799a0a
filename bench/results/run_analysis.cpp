#include "results/run_analysis.hpp"

#include <algorithm>

#include <fmt/format.h>

#include "results/json_fields.hpp"
#include "results/readable.hpp"
#include "results/run_results.hpp"

namespace litbench {
namespace {

using nlohmann::json;

constexpr const char* findings_legend =
    "ratio: time over the one in \"vs\" (the baseline's, or --baseline's), the estimate of paired blocks over visits with its 95% "
    "CI, or, chosen among m members, the 1 - 5%/m CI that all m hold at once (Bonferroni: picking the fastest cannot break it). "
    "FASTER or SLOWER: the CI excludes 1 and the change is over the floor; SAME: equivalent within the floor (its 90% CI inside "
    "it, at 1 - 10%/m for m members); UNSURE: neither. Recommended: the fastest member whose image the family's declared relations allow and that no stress "
    "case found worse than the baseline. ref p99 and max: its error against the float64 reference. stress: its worst verdict in "
    "`litbench stress`.";

std::string self_test_line(const SelfTest& t) {
    if (t.pairs == 0)
        return "No A/A self-test in this run (run --aa measures byte-identical copies of baselines): its false-positive rate on "
               "this machine is unknown.";
    return fmt::format("A/A self-test: {} of {} identical pairs called different on this machine (95% CI of the ratio excludes 1), "
                       "worst |ratio - 1| {:.1f}%; at 95% confidence about 1 in 20 would be by chance.",
                       t.called_different, t.pairs, 100 * t.worst);
}

// The run clocked shaders (run --shader-clock) on some case.
bool any_clocked(const std::vector<CaseResult>& cases) {
    return std::ranges::any_of(cases, [](const CaseResult& c) { return c.clock_ticks_per_fragment > 0; });
}

std::map<std::string, std::string> differences(const RunResults& results, bool clock_trusted) {
    std::map<std::string, std::string> out;
    for (const CaseResult& c : results.cases)
        if (const auto baseline = std::ranges::find(results.cases, c.baseline, &CaseResult::id); baseline != results.cases.end())
            if (std::string why = difference_from_baseline(c, *baseline, clock_trusted); !why.empty()) out[c.id] = std::move(why);
    return out;
}

std::string timed_out_warning(const RunResults& results) {
    std::size_t measured = 0, timed_out = 0;
    for (const CaseResult& c : results.cases)
        if (!c.reused) ++measured, timed_out += c.stop_reason == StopReason::timed_out;
    if (timed_out == 0) return {};
    const RunSettingsRecord s = results.context.settings.value_or(RunSettingsRecord{});
    return fmt::format("{} of {} measured cases timed out (--timeout {} s) before reaching --max-noise {:.3g}%: their intervals are wider",
                       timed_out == measured ? "all" : std::to_string(timed_out), measured, s.timeout_s, 100 * s.max_noise);
}

// The run itself adds up to about one CPU's load; more than half the others
// busy before it started is someone else.
std::string busy_warning(const RunContext& context) {
    const auto& [start, end] = context.machine;
    if (!start || start->load_average.empty() || start->load_average[0] <= 0.5 * context.num_cpus) return {};
    const auto mhz = [](const std::optional<LoadRecord>& r) {
        return r && r->cpu_mhz ? fmt::format("{:.0f} MHz", *r->cpu_mhz) : std::string("unknown");
    };
    const double end_load = end && !end->load_average.empty() ? end->load_average[0] : 0;
    return fmt::format("the machine was busy: load average {:.2f} at the start, {:.2f} at the end, on {} CPUs; CPU clock {} at the "
                       "start, {} at the end",
                       start->load_average[0], end_load, context.num_cpus, mhz(start), mhz(end));
}

std::vector<std::string> warnings(const RunResults& results) {
    std::vector<std::string> out;
    for (std::string w : {timed_out_warning(results), busy_warning(results.context)})
        if (!w.empty()) out.push_back(std::move(w));
    // run/calibration_facts.hpp says what the calibration found wrong.
    if (const json& c = results.context.calibration; c.is_object() && c.contains("warnings") && c["warnings"].is_array())
        for (const json& w : c["warnings"])
            if (w.is_string()) out.push_back(w.get<std::string>());
    return out;
}

void add_machine_state(const RunResults& results, RunAnalysis& a) {
    const json state = recorded_machine_state(results.context);
    if (state.value("runs", 0) == 0) return;
    a.machine_state_differs = state.value("differs", false);
    if (!a.machine_state_differs) {
        a.machine_state_line = fmt::format("history: {}, within its spread", state.value("line", ""));
        return;
    }
    const auto marked = std::ranges::count_if(results.cases, [](const CaseResult& c) { return c.across.in_machine_state; });
    a.machine_state_line = fmt::format("{}: its state differs from its history; {} ratios outside their interval over earlier runs "
                                       "are marked as measured in that machine state",
                                       state.value("line", ""), marked);
}

void add_cost_model(const RunResults& results, RunAnalysis& a) {
    if (a.cost_models.empty()) return;
    a.cost_model_title = "cost model: time = a + b * fragments + c * fragments * lights shaded (the terms its axes vary)";
    a.cost_model_legend = fmt::format("Held out: each case predicted by a fit without it; unexplained: the fit misses the case's CI "
                                      "by more than {:.0f}%.",
                                      100 * unexplained_residual);
    if (std::ranges::any_of(a.cost_models, [](const CostFit& f) { return f.basis == CostBasis::anchor; }))
        a.cost_model_legend += " Times on the anchor: each case's ratio to the anchor workload sampled in the same rounds, times the "
                               "anchor's median over the run, so the machine's drift between the groups a sweep spans cancels.";
    for (const CostFit& f : a.cost_models) a.cost_rows.push_back(cost_row(f));
    if (std::ranges::any_of(a.cost_models, &CostFit::light_count_in_code))
        a.cost_model_notes.push_back("\"a code per light count\": the variant compiles its light count into its code, so each count "
                                     "is a different program, which the driver may compile differently (unrolling short loops, not "
                                     "long ones); its held-out error measures that, not the model, which takes one code with a fixed "
                                     "cost per light.");
    if (a.shader_clock && any_clocked(results.cases))
        a.cost_model_notes.push_back(fmt::format("shader clock {} on this device: {}.", a.shader_clock->trusted ? "trusted" : "NOT trusted",
                                                 a.shader_clock->reason));
    for (const PerLightAgreement& p : same_code_agreement(a.cost_models, results.cases))
        a.cost_model_notes.push_back(fmt::format("{} and {} on {} have the same fragment code: their ns/fragment/light {}.", p.a, p.b,
                                                 p.scene, p.agree ? "agree within their intervals" : "do NOT agree within their intervals"));
}

}  // namespace

CostRow cost_row(const CostFit& f) {
    CostRow row{.variant = f.variant, .scene = f.scene};
    for (const CostTerm& t : f.terms)
        row.terms += fmt::format("{}{} [{}, {}] {}{}", row.terms.empty() ? "" : "; ", readable(t.value), readable(t.low), readable(t.high),
                                 to_string(t.kind), t.determined() ? "" : " (undetermined: its interval holds 0)");
    row.held_out = fmt::format("{:.1f}%{}", 100 * f.held_out_max_error, f.light_count_in_code ? " (a code per light count)" : "");
    std::vector<std::string> unexplained;
    for (const CaseFit& c : f.cases)
        if (c.unexplained) unexplained.push_back(fmt::format("{} ({:+.0f}%)", c.id, 100 * c.residual));
    row.unexplained = unexplained.empty() ? "-" : fmt::format("{}", fmt::join(unexplained, ", "));
    return row;
}

SelfTest self_test(const std::vector<CaseResult>& cases) {
    SelfTest t;
    for (const CaseResult& c : cases) {
        if (!c.aa_copy) continue;
        ++t.pairs;
        if (c.ratio_low > 1 || c.ratio_high < 1) ++t.called_different;
        t.worst = std::max(t.worst, std::abs(c.ratio - 1));
    }
    return t;
}

RunAnalysis analyse_run(const RunResults& results) {
    RunAnalysis a;
    a.cost_models = fit_cost_models(results.cases, anchor_median_ns(results.context));
    a.light_sweeps = light_sweeps(a.cost_models, results.cases);
    const ShaderClockCheck clock = validate_shader_clock(a.cost_models, results.cases);
    if (clock.sweeps > 0 || any_clocked(results.cases))
        a.shader_clock = clock;
    a.why = differences(results, clock.trusted);
    for (const CaseResult& c : results.cases)
        if (std::optional<SampleTimePercentiles> p = sample_time_percentiles(c)) a.sample_times.emplace(c.id, std::move(*p));
    a.self_test = self_test(results.cases);
    for (const Finding& f : results.findings) a.findings.push_back(finding_cells(f));
    a.findings_legend = findings_legend;
    a.self_test_line = self_test_line(a.self_test);
    add_machine_state(results, a);
    a.warnings = warnings(results);
    // A run that reused every case measured nothing, so has no clock to report.
    const bool measured = std::ranges::any_of(results.cases, [](const CaseResult& c) { return !c.reused; });
    if (const auto& t = results.context.timer; t && !t->reason.empty() && measured) a.clock_line = fmt::format("clock: {} ({})", to_string(t->mode), t->reason);
    add_cost_model(results, a);
    return a;
}

using json_fields::field;
using json_fields::Fields;

Fields<FindingCells> fields_of(std::type_identity<FindingCells>) {
    using C = FindingCells;
    return {field("ratio", &C::ratio),           field("ci_note", &C::ci_note),       field("verdict", &C::verdict),
            field("across_note", &C::across_note), field("groups_note", &C::groups_note), field("same", &C::same),
            field("differing", &C::differing),   field("near_floor", &C::near_floor), field("settle", &C::settle),
            field("ref_p99", &C::ref_p99),       field("ref_max", &C::ref_max),       field("stress", &C::stress)};
}

Fields<CostRow> fields_of(std::type_identity<CostRow>) {
    return {field("variant", &CostRow::variant), field("scene", &CostRow::scene), field("terms", &CostRow::terms),
            field("held_out", &CostRow::held_out), field("unexplained", &CostRow::unexplained)};
}

Fields<SelfTest> fields_of(std::type_identity<SelfTest>) {
    return {field("pairs", &SelfTest::pairs), field("called_different", &SelfTest::called_different), field("worst", &SelfTest::worst)};
}

json sentences_json(const RunAnalysis& a) {
    using A = RunAnalysis;
    static const Fields<A> sentences = {
        field("findings", &A::findings),         field("findings_legend", &A::findings_legend),
        field("self_test", &A::self_test),       field("self_test_line", &A::self_test_line),
        field("machine_state_line", &A::machine_state_line), field("machine_state_differs", &A::machine_state_differs),
        field("warnings", &A::warnings),         field("clock_line", &A::clock_line),
        field("cost_model_title", &A::cost_model_title), field("cost_model_legend", &A::cost_model_legend),
        field("cost_rows", &A::cost_rows),       field("cost_model_notes", &A::cost_model_notes)};
    return json_fields::write_fields(a, sentences);
}

}  // namespace litbench
