#include "results/run_results.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include <fmt/core.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "results/cost_model.hpp"
#include "results/light_sweeps.hpp"
#include "results/sweep_order.hpp"

namespace litbench {
namespace {

using nlohmann::json;

// One table drives both directions, so a field cannot be written and forgotten on reading.
template <class T>
struct Field {
    const char* key;
    T CaseResult::*member;
};

const Field<std::string> string_fields[] = {
    {"variant", &CaseResult::variant},   {"family", &CaseResult::family},       {"scene", &CaseResult::scene},
    {"group", &CaseResult::group},       {"baseline", &CaseResult::baseline},
    {"measured_at", &CaseResult::measured_at},
};
const Field<double> number_fields[] = {
    {"mean", &CaseResult::mean_ns},          {"min", &CaseResult::min_ns},
    {"ci_low", &CaseResult::ci_low_ns},      {"ci_high", &CaseResult::ci_high_ns},
    {"noise", &CaseResult::noise},           {"drift", &CaseResult::drift},
    {"measuring_s", &CaseResult::measuring_s}, {"warmup_s", &CaseResult::warmup_s},
    {"compile_s", &CaseResult::compile_s},   {"cpu_wall_time", &CaseResult::cpu_wall_ns},
    {"submit_time", &CaseResult::submit_ns}, {"ratio", &CaseResult::ratio},
    {"ratio_low", &CaseResult::ratio_low},   {"ratio_high", &CaseResult::ratio_high},
    {"ref_max_abs", &CaseResult::ref_max_abs}, {"ref_p99_abs", &CaseResult::ref_p99_abs},
    {"ref_mean_abs", &CaseResult::ref_mean_abs}, {"ref_psnr_db", &CaseResult::ref_psnr_db},
};
const Field<int> int_fields[] = {
    {"width", &CaseResult::width}, {"height", &CaseResult::height},
    {"frames_per_sample", &CaseResult::frames_per_sample}, {"warmup_batches", &CaseResult::warmup_batches},
};
const Field<bool> bool_fields[] = {{"noisy", &CaseResult::noisy}, {"pareto", &CaseResult::pareto}, {"reused", &CaseResult::reused}};

// Written since litbench measured in visits with an anchor; older results
// files lack them and read as one visit without anchor or paired blocks.
const Field<double> paired_number_fields[] = {
    {"ratio_noise", &CaseResult::ratio_noise}, {"anchor_ratio", &CaseResult::anchor_ratio},
    {"anchor_low", &CaseResult::anchor_low},   {"anchor_high", &CaseResult::anchor_high},
};
// Written since intervals are t intervals over visits: the ratio's spread
// on the log scale, for an interval at another confidence (SAME's 90%);
// older files read as no spread known.
const Field<double> spread_fields[] = {{"ratio_log_se", &CaseResult::ratio_log_se}, {"ratio_df", &CaseResult::ratio_df}};
const Field<std::vector<double>> paired_series_fields[] = {
    {"ratio_blocks", &CaseResult::ratio_blocks}, {"anchor_blocks", &CaseResult::anchor_blocks}};
const Field<std::vector<int>> paired_label_fields[] = {
    {"sample_visits", &CaseResult::sample_visits}, {"block_visits", &CaseResult::block_visits}};
const Field<bool> paired_bool_fields[] = {{"aa_copy", &CaseResult::aa_copy}, {"cpu_bound", &CaseResult::cpu_bound}};

// Written only where the driver counted (fragment_invocations > 0); read where present.
const Field<std::uint64_t> count_fields[] = {
    {"vertex_invocations", &CaseResult::vertex_invocations},
    {"fragment_invocations", &CaseResult::fragment_invocations},
    {"clipping_input_primitives", &CaseResult::clipping_input_primitives},
    {"clipping_output_primitives", &CaseResult::clipping_output_primitives},
    {"covered_pixels", &CaseResult::covered_pixels},
    {"lights", &CaseResult::lights},
};
const Field<double> count_number_fields[] = {
    {"ns_per_fragment", &CaseResult::ns_per_fragment},
    {"ns_per_fragment_light", &CaseResult::ns_per_fragment_light},
    {"overdraw", &CaseResult::overdraw},
    {"clock_ticks_per_fragment", &CaseResult::clock_ticks_per_fragment},
};

template <class T>
struct FindingField {
    const char* key;
    T Finding::*member;
};
const FindingField<std::string> finding_strings[] = {
    {"family", &Finding::family},         {"where", &Finding::where},           {"against", &Finding::against},
    {"recommended", &Finding::recommended}, {"why", &Finding::why},             {"shown_group", &Finding::shown_group},
    {"verdict", &Finding::verdict},       {"stress", &Finding::stress},         {"stress_case", &Finding::stress_case},
    {"passed_over", &Finding::passed_over},
};
const FindingField<double> finding_numbers[] = {
    {"ratio", &Finding::ratio},         {"ratio_low", &Finding::ratio_low},     {"ratio_high", &Finding::ratio_high},
    {"ratio_min", &Finding::ratio_min}, {"ratio_max", &Finding::ratio_max},     {"floor", &Finding::floor},
    {"ref_p99_abs", &Finding::ref_p99_abs}, {"ref_max_abs", &Finding::ref_max_abs},
};
// Written since the history; 1 in older files (with across_runs 0).
const FindingField<double> finding_across_numbers[] = {
    {"across_ratio", &Finding::across_ratio}, {"across_low", &Finding::across_low}, {"across_high", &Finding::across_high}};
// Written since findings said SAME, near the floor and what would settle UNSURE; absent in older files.
const FindingField<std::string> finding_answer_strings[] = {
    {"same_widest", &Finding::same_widest}, {"differing", &Finding::differing},         {"settle_member", &Finding::settle_member},
    {"settle", &Finding::settle},           {"settle_command", &Finding::settle_command},
};
const FindingField<double> finding_answer_numbers[] = {
    {"same_ratio", &Finding::same_ratio}, {"same_low", &Finding::same_low}, {"same_high", &Finding::same_high},
    {"same_confidence", &Finding::same_confidence}, {"settle_s", &Finding::settle_s},
};

// JSON has no infinity: a perfect PSNR is written as null and read back as inf.
json finite_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json aggregate_entry(const CaseResult& c) {
    json e = {{"name", c.id + "_median"}, {"run_name", c.id},     {"run_type", "aggregate"}, {"aggregate_name", "median"},
              {"repetitions", c.samples_ns.size()}, {"threads", 1}, {"iterations", c.frames_per_sample},
              {"real_time", c.median_ns}, {"cpu_time", c.cpu_time_ns}, {"time_unit", "ns"}};
    e["gpu_time"] = c.clock == TimerMode::wall ? json(nullptr) : json(c.median_ns);
    e["samples"] = c.samples_ns.size();
    e["outliers"] = c.outliers;
    e["cpu_iterations"] = c.cpu_iterations;
    e["axes"] = c.axes;
    e["noise_history"] = c.noise_history;
    for (const auto& f : string_fields) e[f.key] = c.*f.member;
    e["clock"] = to_string(c.clock);
    e["stop_reason"] = to_string(c.stop_reason);
    for (const auto& f : number_fields) e[f.key] = finite_or_null(c.*f.member);
    for (const auto& f : int_fields) e[f.key] = c.*f.member;
    for (const auto& f : bool_fields) e[f.key] = c.*f.member;
    e["visits"] = c.visits;
    e["draws_per_frame"] = c.draws_per_frame;
    e["source_hash"] = c.source_hash;
    for (const auto& f : paired_number_fields) e[f.key] = finite_or_null(c.*f.member);
    for (const auto& f : spread_fields) e[f.key] = finite_or_null(c.*f.member);
    for (const auto& f : paired_series_fields) e[f.key] = c.*f.member;
    for (const auto& f : paired_label_fields) e[f.key] = c.*f.member;
    for (const auto& f : paired_bool_fields) e[f.key] = c.*f.member;
    if (c.fragment_invocations > 0) {
        for (const auto& f : count_fields) e[f.key] = c.*f.member;
        for (const auto& f : count_number_fields) e[f.key] = c.*f.member;
        e["light_culling"] = name_of(light_culling_names, c.light_culling);
        e["light_count_in_code"] = c.light_count_in_code;
        e["light_fragments"] = c.light_fragments;
    }
    if (c.instruction_mix) e["instruction_mix"] = to_json(*c.instruction_mix);
    if (c.across.runs > 0)
        e["across_runs"] = {{"runs", c.across.runs}, {"ratio", c.across.ratio}, {"low", c.across.low}, {"high", c.across.high},
                            {"in_machine_state", c.across.in_machine_state}};
    return e;
}


const json& present(const json& e, const char* key, const std::string& where) {
    if (!e.contains(key)) throw InputError(fmt::format("{}: missing key '{}'", where, key));
    return e.at(key);
}

// A number overflowing double parses as inf, and nlohmann would cast a float
// or a negative number to an integer unchecked: every number is checked here.
template <class T>
T checked_number(const json& v, const std::string& what) {
    if (!v.is_number()) throw InputError(fmt::format("{} has the wrong type ({}), expected a number", what, v.type_name()));
    if constexpr (std::is_floating_point_v<T>) {
        const T x = v.get<T>();
        if (!std::isfinite(x)) throw InputError(fmt::format("{} must be a finite number", what));
        return x;
    } else {
        const bool fits = v.is_number_unsigned() ? std::in_range<T>(v.get<std::uint64_t>())
                                                 : v.is_number_integer() && std::in_range<T>(v.get<std::int64_t>());
        if (!fits) throw InputError(fmt::format("{} must be an integer within [{}, {}], got {}", what,
                                                std::numeric_limits<T>::min(), std::numeric_limits<T>::max(), v.dump()));
        return static_cast<T>(v.is_number_unsigned() ? v.get<std::uint64_t>() : v.get<std::int64_t>());
    }
}

template <class T>
T field(const json& e, const char* key, const std::string& where) {
    const json& v = present(e, key, where);
    if constexpr (std::is_arithmetic_v<T> && !std::is_same_v<T, bool>) {
        return checked_number<T>(v, fmt::format("{}: key '{}'", where, key));
    } else {
        try {
            return v.get<T>();
        } catch (const json::exception&) {
            throw InputError(fmt::format("{}: key '{}' has the wrong type ({})", where, key, v.type_name()));
        }
    }
}

std::vector<std::pair<double, double>> noise_history(const json& e, const std::string& where) {
    const json& v = present(e, "noise_history", where);
    if (!v.is_array()) throw InputError(fmt::format("{}: key 'noise_history' has the wrong type ({})", where, v.type_name()));
    std::vector<std::pair<double, double>> out;
    for (std::size_t i = 0; i < v.size(); ++i) {
        const std::string what = fmt::format("{}: noise_history[{}]", where, i);
        if (!v[i].is_array() || v[i].size() != 2) throw InputError(what + " must be a pair [seconds, noise]");
        out.emplace_back(checked_number<double>(v[i][0], what), checked_number<double>(v[i][1], what));
    }
    return out;
}

// A closed set's name, read through its table.
template <class Value, std::size_t N>
Value named_field(const NamedValue<Value> (&table)[N], const json& e, const char* key, const std::string& where) {
    const std::string name = field<std::string>(e, key, where);
    if (const std::optional<Value> value = value_named(table, name)) return *value;
    throw InputError(fmt::format("{}: key '{}' is '{}', expected one of: {}", where, key, name, names_of(table)));
}

double number_or_inf(const json& e, const char* key, const std::string& where) {
    if (e.contains(key) && e.at(key).is_null()) return INFINITY;
    return field<double>(e, key, where);
}

ProgramMix mix_from(const json& j, const std::string& where) {
    ProgramMix mix;
    for (const auto& [stage, counts] : {std::pair{"vertex", &mix.vertex}, {"fragment", &mix.fragment}}) {
        const json& s = present(j, stage, where);
        for (const MixField& f : instruction_mix_fields)
            // Schema version 1 counted SSBO loads among the uniform loads.
            if (f.member != &InstructionMix::storage_loads || s.contains(f.key)) counts->*f.member = field<int>(s, f.key, where + "." + stage);
    }
    return mix;
}

// Written where the history had at least 3 earlier runs of the case.
AcrossRuns across_from(const json& e, const std::string& where) {
    return {.runs = field<int>(e, "runs", where), .ratio = field<double>(e, "ratio", where), .low = field<double>(e, "low", where),
            .high = field<double>(e, "high", where), .in_machine_state = field<bool>(e, "in_machine_state", where)};
}

CaseResult case_from(const json& e, const std::string& where) {
    CaseResult c;
    c.id = field<std::string>(e, "run_name", where);
    c.median_ns = field<double>(e, "real_time", where);
    c.cpu_time_ns = field<double>(e, "cpu_time", where);
    c.outliers = field<std::size_t>(e, "outliers", where);
    c.cpu_iterations = field<std::int64_t>(e, "cpu_iterations", where);
    c.axes = field<std::map<std::string, std::string>>(e, "axes", where);
    c.noise_history = noise_history(e, where);
    for (const auto& f : string_fields) c.*f.member = field<std::string>(e, f.key, where);
    c.clock = named_field(timer_mode_names, e, "clock", where);
    c.stop_reason = named_field(stop_reason_names, e, "stop_reason", where);
    for (const auto& f : number_fields) c.*f.member = number_or_inf(e, f.key, where);
    for (const auto& f : int_fields) c.*f.member = field<int>(e, f.key, where);
    for (const auto& f : bool_fields) c.*f.member = field<bool>(e, f.key, where);
    if (e.contains("visits")) {
        c.visits = field<int>(e, "visits", where);
        c.draws_per_frame = field<int>(e, "draws_per_frame", where);
        c.source_hash = field<std::string>(e, "source_hash", where);
        for (const auto& f : paired_number_fields) c.*f.member = number_or_inf(e, f.key, where);
        for (const auto& f : spread_fields)
            if (e.contains(f.key)) c.*f.member = number_or_inf(e, f.key, where);
        for (const auto& f : paired_series_fields) c.*f.member = field<std::vector<double>>(e, f.key, where);
        for (const auto& f : paired_label_fields) c.*f.member = field<std::vector<int>>(e, f.key, where);
        for (const auto& f : paired_bool_fields) c.*f.member = field<bool>(e, f.key, where);
    }
    if (e.contains("fragment_invocations")) {
        for (const auto& f : count_fields) c.*f.member = field<std::uint64_t>(e, f.key, where);
        for (const auto& f : count_number_fields) c.*f.member = field<double>(e, f.key, where);
        // Written since culled variants were told apart; older files read as unculled.
        if (e.contains("light_culling")) c.light_culling = named_field(light_culling_names, e, "light_culling", where);
        // Written since the cost model told one code from a code per light count.
        if (e.contains("light_count_in_code")) c.light_count_in_code = field<bool>(e, "light_count_in_code", where);
        // Written since draws were counted apart; before, every draw shaded every light drawn.
        c.light_fragments = e.contains("light_fragments") ? field<std::uint64_t>(e, "light_fragments", where)
                                                          : c.fragment_invocations * c.lights;
    }
    if (e.contains("instruction_mix")) c.instruction_mix = mix_from(e.at("instruction_mix"), where + ": instruction_mix");
    if (e.contains("across_runs")) c.across = across_from(e.at("across_runs"), where + ": across_runs");
    return c;
}

json finding_json(const Finding& f) {
    json e = {{"groups", f.groups}, {"scored", f.scored}, {"across_runs", f.across_runs}, {"in_machine_state", f.in_machine_state}};
    for (const auto& k : finding_strings) e[k.key] = f.*k.member;
    for (const auto& k : finding_numbers) e[k.key] = finite_or_null(f.*k.member);
    for (const auto& k : finding_across_numbers) e[k.key] = finite_or_null(f.*k.member);
    e["confidence"] = f.confidence, e["chosen_among"] = f.chosen_among;
    e["same_as"] = f.same_as, e["near_floor"] = f.near_floor, e["settle_visits"] = f.settle_visits;
    for (const auto& k : finding_answer_strings) e[k.key] = f.*k.member;
    for (const auto& k : finding_answer_numbers) e[k.key] = finite_or_null(f.*k.member);
    return e;
}

Finding finding_from(const json& e, const std::string& where) {
    if (!e.is_object()) throw InputError(where + ": expected an object");
    Finding f;
    f.groups = field<std::vector<std::string>>(e, "groups", where);
    f.scored = field<bool>(e, "scored", where);
    if (e.contains("across_runs")) {  // since the history
        f.across_runs = field<int>(e, "across_runs", where);
        f.in_machine_state = field<bool>(e, "in_machine_state", where);
    }
    for (const auto& k : finding_strings) f.*k.member = field<std::string>(e, k.key, where);
    for (const auto& k : finding_numbers) f.*k.member = number_or_inf(e, k.key, where);
    if (e.contains("across_runs"))
        for (const auto& k : finding_across_numbers) f.*k.member = number_or_inf(e, k.key, where);
    if (e.contains("confidence")) {  // since the pick among members was corrected for; before, every interval was 95%
        f.confidence = field<double>(e, "confidence", where);
        f.chosen_among = field<int>(e, "chosen_among", where);
    }
    if (e.contains("near_floor")) {  // since findings said SAME, near the floor and what would settle UNSURE
        f.same_as = field<std::vector<std::string>>(e, "same_as", where);
        f.near_floor = field<bool>(e, "near_floor", where);
        f.settle_visits = field<int>(e, "settle_visits", where);
        for (const auto& k : finding_answer_strings) f.*k.member = field<std::string>(e, k.key, where);
        for (const auto& k : finding_answer_numbers) f.*k.member = number_or_inf(e, k.key, where);
    }
    return f;
}

}  // namespace

double anchor_median_ns(const RunResults& results) {
    // A snapshot written while the run goes has no context yet.
    if (!results.context.is_object() || !results.context.contains("anchor")) return 0;
    const json& a = results.context.at("anchor");
    return a.is_object() && a.contains("median_ns") && a.at("median_ns").is_number() ? a.at("median_ns").get<double>() : 0.0;
}

std::string anchor_hash(const RunResults& results) {
    const json a = results.context.is_object() ? results.context.value("anchor", json::object()) : json::object();
    return a.is_object() ? a.value("hash", "") : "";
}

json recorded_machine_state(const RunResults& results) {
    const json history = results.context.is_object() ? results.context.value("history", json::object()) : json::object();
    const json state = history.is_object() ? history.value("machine_state", json::object()) : json::object();
    return state.is_object() ? state : json::object();
}

json to_json(const RunResults& results) {
    json j = {{"schema_version", results_schema_version},
              {"context", results.context},
              {"benchmarks", json::array()},
              {"findings", json::array()}};
    for (const Finding& f : results.findings) j["findings"].push_back(finding_json(f));
    const std::vector<CostFit> fits = fit_cost_models(results.cases, anchor_median_ns(results));
    const ShaderClockCheck clock = validate_shader_clock(fits, results.cases);
    for (const CaseResult& c : results.cases) {
        for (std::size_t i = 0; i < c.samples_ns.size(); ++i)
            j["benchmarks"].push_back({{"name", c.id}, {"run_name", c.id}, {"run_type", "iteration"},
                                       {"repetitions", c.samples_ns.size()}, {"repetition_index", i}, {"threads", 1},
                                       {"iterations", c.frames_per_sample}, {"real_time", c.samples_ns[i]},
                                       {"cpu_time", c.samples_ns[i]}, {"time_unit", "ns"}});
        json entry = aggregate_entry(c);
        if (const auto baseline = std::ranges::find(results.cases, c.baseline, &CaseResult::id); baseline != results.cases.end())
            if (const std::string why = difference_from_baseline(c, *baseline, clock.trusted); !why.empty()) entry["why"] = why;
        j["benchmarks"].push_back(std::move(entry));
    }
    // Derived from the cases, so never read back: written for the report and other tools.
    j["cost_model"] = to_json(fits);
    j["light_sweeps"] = to_json(light_sweeps(fits, results.cases));
    if (clock.sweeps > 0 || std::ranges::any_of(results.cases, [](const CaseResult& c) { return c.clock_ticks_per_fragment > 0; }))
        j["shader_clock"] = to_json(clock);
    return j;
}

RunResults from_json(const json& j, const std::string& source) {
    if (!j.is_object() || !j.contains("benchmarks") || !j["benchmarks"].is_array())
        throw InputError(fmt::format("{}: missing key 'benchmarks' (not a litbench results file: no benchmarks[] array)", source));
    if (j.contains("schema_version")) {
        const int version = field<int>(j, "schema_version", source);
        if (version > results_schema_version)
            throw InputError(fmt::format("{}: schema_version {} is newer than this litbench reads ({}): update litbench to read it",
                                         source, version, results_schema_version));
    }
    RunResults r;
    r.context = j.value("context", json::object());
    std::map<std::string, std::vector<double>> samples;
    for (std::size_t i = 0; i < j["benchmarks"].size(); ++i) {
        const json& e = j["benchmarks"][i];
        const std::string where = fmt::format("{}: benchmarks[{}]", source, i);
        if (!e.is_object()) throw InputError(where + ": expected an object");
        const std::string type = field<std::string>(e, "run_type", where);
        if (type == "iteration") samples[field<std::string>(e, "run_name", where)].push_back(field<double>(e, "real_time", where));
        else if (type == "aggregate" && field<std::string>(e, "aggregate_name", where) == "median") r.cases.push_back(case_from(e, where));
    }
    for (CaseResult& c : r.cases) c.samples_ns = samples[c.id];
    if (j.contains("findings")) {  // since litbench recommended a variant per family
        if (!j["findings"].is_array()) throw InputError(fmt::format("{}: key 'findings' has the wrong type, expected an array", source));
        for (std::size_t i = 0; i < j["findings"].size(); ++i)
            r.findings.push_back(finding_from(j["findings"][i], fmt::format("{}: findings[{}]", source, i)));
    }
    return r;
}

RunResults read_results(const std::filesystem::path& file_or_folder) {
    const auto file = std::filesystem::is_directory(file_or_folder) ? file_or_folder / "results.json" : file_or_folder;
    std::ifstream in(file);
    if (!in) throw InputError(fmt::format("{}: cannot read results", file.string()));
    json j;
    try {
        j = json::parse(in);
    } catch (const json::parse_error& e) {
        throw InputError(fmt::format("{}: not JSON, malformed at byte {}: {}", file.string(), e.byte, e.what()));
    } catch (const json::out_of_range& e) {
        // A number past double's range ("1e999"): nlohmann refuses it while parsing.
        throw InputError(fmt::format("{}: {}", file.string(), e.what()));
    }
    return from_json(j, file.string());
}

namespace {

void write_text(const std::filesystem::path& file, const std::string& text) {
    write_atomically(file, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary);
        out << text;
        if (!out.flush()) throw InputError(fmt::format("{}: cannot write", file.string()));
    });
}

std::string samples_csv(const RunResults& results) {
    std::ostringstream csv;
    csv << "case,index,ns_per_frame\n";
    for (const CaseResult& c : results.cases)
        for (std::size_t i = 0; i < c.samples_ns.size(); ++i) csv << '"' << c.id << "\"," << i << ',' << c.samples_ns[i] << '\n';
    return csv.str();
}

}  // namespace

void write_results_json(const std::filesystem::path& folder, const RunResults& results) {
    write_text(folder / "results.json", to_json(results).dump(1));
}

void write_results(const std::filesystem::path& folder, const RunResults& results) {
    write_results_json(folder, results);
    write_text(folder / "samples.csv", samples_csv(results));
    write_text(folder / "summary.md", summary_markdown(results));
}

namespace {

// A zero derived figure was not counted (no pipeline statistics, or no lights).
std::string counted(double value, const char* format) { return value > 0 ? fmt::format(fmt::runtime(format), value) : "-"; }

std::string counts_cells(const CaseResult& c) {
    return fmt::format("{} | {} | {}", counted(c.ns_per_fragment, "{:.3g}"), counted(c.ns_per_fragment_light, "{:.3g}"),
                       counted(c.overdraw, "{:.3f}"));
}

}  // namespace

std::string summary_markdown(const RunResults& results) {
    std::string md;
    if (!results.findings.empty()) {
        md += "\n### Findings\n\n";
        for (const Finding& f : results.findings) md += "- " + finding_line(f) + "\n";
    }
    // The history's verdict on the machine (history/run_spread.hpp writes the line).
    const json state = recorded_machine_state(results);
    if (state.value("runs", 0) > 0)
        md += fmt::format("\nMachine state: {}{}.\n", state.value("line", ""),
                          state.value("differs", false) ? ": it differs from its history" : ", within its spread");
    return md + group_tables_markdown(results);
}

namespace {

// One group's table: its members in their stored order (the baseline first).
std::string group_table_markdown(const std::vector<const CaseResult*>& group) {
    const CaseResult& first = *group.front();
    std::string md = fmt::format("\n### {}\n\n| variant | ms/frame | ±95% | vs {} | vs anchor | samples | visits | stop | ref max | ref p99 | front "
                                 "| ns/frag | ns/frag/light | overdraw |\n"
                                 "|---|---:|---:|---:|---:|---:|---:|---|---:|---:|:-:|---:|---:|---:|\n",
                                 first.group, first.baseline.substr(0, first.baseline.find('@')));
    for (const CaseResult* member : group) {
        const CaseResult& c = *member;
        const double half = (c.ci_high_ns - c.ci_low_ns) / 2;
        // A run with --no-reference leaves the error fields at zero; a real perfect match has an infinite PSNR.
        const bool scored = c.ref_psnr_db != 0;
        const std::string anchor = c.anchor_ratio > 0 ? fmt::format("{:.3f}", c.anchor_ratio) : "-";
        md += fmt::format("| {}{} | {:.3f} | {:.1f}% | {:.3f} [{:.3f}, {:.3f}] | {} | {} | {} | {}{} | {} | {} | {} | {} |\n", c.variant,
                          c.aa_copy ? " (A/A copy)" : "", c.median_ns * 1e-6, 100 * half / c.median_ns, c.ratio, c.ratio_low,
                          c.ratio_high, anchor, c.samples_ns.size(), c.visits, to_string(c.stop_reason), c.reused ? " (reused)" : "",
                          scored ? fmt::format("{:.2e}", c.ref_max_abs) : "-", scored ? fmt::format("{:.2e}", c.ref_p99_abs) : "-",
                          c.pareto ? "*" : "", counts_cells(c));
    }
    return md;
}

}  // namespace

std::string group_tables_markdown(const RunResults& results) {
    std::string md;
    if (const SelfTest t = self_test(results.cases); t.pairs > 0)
        md += fmt::format("\nA/A self-test, measured on this machine: {} of {} identical pairs called different (95% CI excludes 1); "
                          "worst |ratio - 1| {:.1f}%.\n",
                          t.called_different, t.pairs, 100 * t.worst);
    for (const std::vector<const CaseResult*>& group : groups_in_sweep_order(results.cases)) md += group_table_markdown(group);
    return md + cost_model_markdown(fit_cost_models(results.cases, anchor_median_ns(results)), results.cases);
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

}  // namespace litbench
