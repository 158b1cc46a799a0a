#include "results/stress_results.hpp"

#include <cmath>
#include <fstream>
#include <map>

#include <fmt/core.h>

#include "core/atomic_file.hpp"
#include "core/error.hpp"

namespace litbench {
namespace {

using nlohmann::json;

// JSON has no infinity: a NaN pixel's error is written as null.
json number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

json score_json(const StressScore& s) {
    return {{"variant", s.variant},
            {"case", s.stress_case},
            {"verdict", to_string(s.verdict)},
            {"reason", s.reason},
            {"light_count", s.light_count},
            {"nan", s.nan},
            {"inf", s.inf},
            {"max_error", number(s.max_error)},
            {"max_error_at", {s.max_x, s.max_y}},
            {"p99_error", number(s.p99_error)},
            {"hard_pixels", s.hard_pixels},
            {"edge_pixels", s.edge_pixels},
            {"jitter_changed_pixels", s.jitter_changed},
            {"jitter_off_edge_pixels", s.jitter_off_edge}};
}

json case_json(const StressCase& c) {
    return {{"name", c.name},
            {"file", c.file.string()},
            {"description", c.description},
            {"scene", c.base_scene},
            {"size", {c.width, c.height}},
            {"tolerance", {{"max_abs", c.tolerance.max_abs}, {"mean_abs", c.tolerance.mean_abs}, {"edge_fraction", c.tolerance.edge_fraction}}},
            {"catches", c.catches},
            {"holds", c.holds}};
}

StressVerdict verdict_named(const std::string& name, const std::string& where) {
    for (const StressVerdict v : {StressVerdict::robust, StressVerdict::fragile, StressVerdict::broken, StressVerdict::skipped})
        if (name == to_string(v)) return v;
    throw InputError(fmt::format("{}: unknown verdict '{}' (robust, fragile, broken or skipped)", where, name));
}

std::string text_at(const json& score, const char* key, const std::string& where) {
    if (!score.contains(key) || !score[key].is_string()) throw InputError(fmt::format("{}: key '{}' missing or not a string", where, key));
    return score[key].get<std::string>();
}

}  // namespace

int severity(StressVerdict v) {
    switch (v) {
        case StressVerdict::skipped: return 0;
        case StressVerdict::robust: return 1;
        case StressVerdict::fragile: return 2;
        case StressVerdict::broken: return 3;
    }
    return 0;
}

std::vector<StressScore> read_stress_scores(const std::filesystem::path& stress_json) {
    std::ifstream in(stress_json);
    if (!in) throw InputError(fmt::format("{}: cannot read", stress_json.string()));
    const json j = json::parse(in, nullptr, false);
    if (j.is_discarded() || !j.is_object() || !j.contains("scores") || !j["scores"].is_array())
        throw InputError(fmt::format("{}: not a litbench stress.json (no scores[] array)", stress_json.string()));
    std::vector<StressScore> scores;
    for (std::size_t i = 0; i < j["scores"].size(); ++i) {
        const std::string where = fmt::format("{}: scores[{}]", stress_json.string(), i);
        const json& s = j["scores"][i];
        if (!s.is_object()) throw InputError(where + ": expected an object");
        scores.push_back({.variant = text_at(s, "variant", where), .stress_case = text_at(s, "case", where),
                          .verdict = verdict_named(text_at(s, "verdict", where), where)});
    }
    return scores;
}

std::vector<VariantStressSummary> summarise_by_variant(const StressReport& report) {
    std::vector<VariantStressSummary> out;
    std::map<std::string, std::size_t> index;
    for (const StressScore& s : report.scores) {
        const auto [it, inserted] = index.try_emplace(s.variant, out.size());
        if (inserted) out.push_back({.variant = s.variant});
        VariantStressSummary& v = out[it->second];
        switch (s.verdict) {
            case StressVerdict::robust: ++v.robust; break;
            case StressVerdict::fragile: ++v.fragile; break;
            case StressVerdict::broken: ++v.broken; break;
            case StressVerdict::skipped: ++v.skipped; break;
        }
        if (severity(s.verdict) > severity(v.worst)) v.worst = s.verdict, v.worst_case = s.stress_case;
    }
    return out;
}

json to_json(const StressReport& report, const json& context) {
    json j = {{"context", context}, {"cases", json::array()}, {"scores", json::array()}, {"variants", json::array()}};
    for (const StressCase& c : report.cases) j["cases"].push_back(case_json(c));
    for (const StressScore& s : report.scores) j["scores"].push_back(score_json(s));
    for (const VariantStressSummary& v : summarise_by_variant(report))
        j["variants"].push_back({{"variant", v.variant},
                                 {"worst", to_string(v.worst)},
                                 {"worst_case", v.worst_case},
                                 {"robust", v.robust},
                                 {"fragile", v.fragile},
                                 {"broken", v.broken},
                                 {"skipped", v.skipped}});
    return j;
}

void write_stress_results(const std::filesystem::path& folder, const StressReport& report, const json& context) {
    const std::filesystem::path file = folder / "stress.json";
    write_atomically(file, [&](const std::filesystem::path& temporary) {
        std::ofstream out(temporary);
        out << to_json(report, context).dump(2) << "\n";
        if (!out.flush()) throw InputError(fmt::format("{}: cannot write", file.string()));
    });
}

}  // namespace litbench
