#include "results/run_results.hpp"

#include <algorithm>
#include <fstream>
#include <limits>
#include <sstream>
#include <utility>

#include <fmt/core.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"
#include "results/case_json.hpp"
#include "results/summary_markdown.hpp"

namespace litbench {

using json_fields::Fields;

namespace {

using nlohmann::json;

json iteration_entry(const CaseResult& c, std::size_t i) {
    return {{"name", c.id}, {"run_name", c.id}, {"run_type", "iteration"}, {"repetitions", c.samples_ns.size()}, {"repetition_index", i},
            {"threads", 1}, {"iterations", c.frames_per_sample}, {"real_time", c.samples_ns[i]}, {"cpu_time", c.samples_ns[i]},
            {"time_unit", "ns"}};
}

template <class T>
T required(const json& e, const char* key, const std::string& where) {
    if (!e.contains(key)) throw InputError(fmt::format("{}: missing key '{}'", where, key));
    return json_fields::Coder<T>::read(e.at(key), json_fields::key_at(where, key));
}

// The analysis's per-case part sits with the case, where Google Benchmark's readers look.
void add_case_analysis(const RunAnalysis& a, const std::string& id, json& entry) {
    if (const auto why = a.why.find(id); why != a.why.end()) entry["why"] = why->second;
    if (const auto times = a.sample_times.find(id); times != a.sample_times.end()) entry.update(to_json(times->second));
}

void write_analysis(const RunAnalysis& a, json& j) {
    j["analysis"] = sentences_json(a);
    j["cost_model"] = to_json(a.cost_models);
    j["light_sweeps"] = to_json(a.light_sweeps);
    if (a.shader_clock) j["shader_clock"] = to_json(*a.shader_clock);
}

std::vector<Finding> findings_from(const json& j, const std::string& source) {
    std::vector<Finding> out;
    if (!j.contains("findings")) return out;  // before litbench recommended a variant per family
    if (!j["findings"].is_array()) throw InputError(fmt::format("{}: key 'findings' has the wrong type, expected an array", source));
    for (std::size_t i = 0; i < j["findings"].size(); ++i)
        out.push_back(json_fields::Coder<Finding>::read(j["findings"][i], fmt::format("{}: findings[{}]", source, i)));
    return out;
}

void check_schema_version(const json& j, const std::string& source) {
    if (!j.contains("schema_version")) return;
    const int version = required<int>(j, "schema_version", source);
    if (version > results_schema_version)
        throw InputError(fmt::format("{}: schema_version {} is newer than this litbench reads ({}): update litbench to read it", source,
                                     version, results_schema_version));
}

}  // namespace

json to_json(const RunResults& results) {
    json j = {{"schema_version", results_schema_version}, {"context", to_json(results.context)}, {"benchmarks", json::array()},
              {"findings", json::array()}};
    for (const Finding& f : results.findings) j["findings"].push_back(json_fields::Coder<Finding>::write(f));
    for (const CaseResult& c : results.cases) {
        for (std::size_t i = 0; i < c.samples_ns.size(); ++i) j["benchmarks"].push_back(iteration_entry(c, i));
        json entry = case_entry(c);
        if (results.analysis) add_case_analysis(*results.analysis, c.id, entry);
        j["benchmarks"].push_back(std::move(entry));
    }
    if (results.analysis) write_analysis(*results.analysis, j);
    return j;
}

RunResults from_json(const json& j, const std::string& source) {
    if (!j.is_object() || !j.contains("benchmarks") || !j["benchmarks"].is_array())
        throw InputError(fmt::format("{}: missing key 'benchmarks' (not a litbench results file: no benchmarks[] array)", source));
    check_schema_version(j, source);
    RunResults r;
    if (j.contains("context")) r.context = context_from(j["context"], source + ": context");
    std::map<std::string, std::vector<double>> samples;
    for (std::size_t i = 0; i < j["benchmarks"].size(); ++i) {
        const json& e = j["benchmarks"][i];
        const std::string where = fmt::format("{}: benchmarks[{}]", source, i);
        if (!e.is_object()) throw InputError(where + ": expected an object");
        const auto type = required<std::string>(e, "run_type", where);
        if (type == "iteration") samples[required<std::string>(e, "run_name", where)].push_back(required<double>(e, "real_time", where));
        else if (type == "aggregate" && required<std::string>(e, "aggregate_name", where) == "median") r.cases.push_back(case_from(e, where));
    }
    for (CaseResult& c : r.cases) c.samples_ns = samples[c.id];
    r.findings = findings_from(j, source);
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

}  // namespace litbench
