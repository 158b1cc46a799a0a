#include "results/light_sweeps.hpp"

#include <algorithm>
#include <optional>
#include <tuple>

#include "spec/axis.hpp"

namespace litbench {
namespace {

using SeriesKey = std::tuple<std::string, std::string, std::map<std::string, std::string>>;  // family, scene, other axes

std::optional<SweepLine> line_of(const CostFit& fit, double fragments) {
    const CostTerm* per_light = fit.term(CostTermKind::per_fragment_light);
    if (!per_light || fit.light_count_in_code || fit.light_culling != LightCulling::none) return std::nullopt;
    SweepLine line{.variant = fit.variant, .fixed_ns = fit.term(CostTermKind::fixed)->value};
    if (const CostTerm* per_fragment = fit.term(CostTermKind::per_fragment)) line.fixed_ns += per_fragment->value * fragments;
    line.per_light_ns = per_light->value * fragments;
    line.per_light_low = per_light->low * fragments, line.per_light_high = per_light->high * fragments;
    return line;
}

void find_crossovers(LightSweep& sweep) {
    for (std::size_t i = 0; i < sweep.lines.size(); ++i)
        for (std::size_t j = i + 1; j < sweep.lines.size(); ++j) {
            const SweepLine &p = sweep.lines[i], &q = sweep.lines[j];
            if (p.per_light_ns == q.per_light_ns) continue;
            const double lights = (q.fixed_ns - p.fixed_ns) / (p.per_light_ns - q.per_light_ns);
            if (lights < sweep.fewest_lights || lights > sweep.most_lights) continue;
            const bool p_first = p.per_light_ns > q.per_light_ns;  // the steeper one is faster before the crossing
            sweep.crossovers.push_back({p_first ? p.variant : q.variant, p_first ? q.variant : p.variant, lights, p.at(lights)});
        }
    std::ranges::sort(sweep.crossovers, {}, &SweepCrossover::lights);
}

}  // namespace

std::vector<LightSweep> light_sweeps(const std::vector<CostFit>& fits, const std::vector<CaseResult>& cases) {
    const std::string lights_axis = name_of(builtin_axis_names, BuiltinAxis::lights);
    std::map<SeriesKey, std::vector<const CaseResult*>> series;
    for (const CaseResult& c : cases) {
        if (c.aa_copy || !c.axes.contains(lights_axis)) continue;
        auto others = c.axes;
        others.erase(lights_axis);
        series[{c.family, c.scene, others}].push_back(&c);
    }
    std::vector<LightSweep> out;
    for (const auto& [key, members] : series) {
        const auto [fewest, most] = std::ranges::minmax(members, {}, &CaseResult::lights);
        if (fewest->lights == most->lights) continue;
        LightSweep sweep{std::get<0>(key), std::get<1>(key), std::get<2>(key), static_cast<double>(fewest->lights),
                         static_cast<double>(most->lights), {}, {}};
        for (const CostFit& fit : fits) {
            const auto member = std::ranges::find(members, fit.variant, &CaseResult::variant);
            if (fit.family != sweep.family || fit.scene != sweep.scene || member == members.end()) continue;
            if (auto line = line_of(fit, static_cast<double>((*member)->fragment_invocations))) sweep.lines.push_back(*line);
        }
        find_crossovers(sweep);
        if (!sweep.lines.empty()) out.push_back(std::move(sweep));
    }
    return out;
}

nlohmann::json to_json(const std::vector<LightSweep>& sweeps) {
    nlohmann::json j = nlohmann::json::array();
    for (const LightSweep& s : sweeps) {
        nlohmann::json e = {{"family", s.family}, {"scene", s.scene}, {"axes", s.axes}, {"fewest_lights", s.fewest_lights},
                            {"most_lights", s.most_lights}, {"lines", nlohmann::json::array()}, {"crossovers", nlohmann::json::array()}};
        for (const SweepLine& l : s.lines)
            e["lines"].push_back({{"variant", l.variant}, {"fixed_ns", l.fixed_ns}, {"per_light_ns", l.per_light_ns},
                                  {"per_light_low", l.per_light_low}, {"per_light_high", l.per_light_high}});
        for (const SweepCrossover& x : s.crossovers)
            e["crossovers"].push_back({{"a", x.a}, {"b", x.b}, {"lights", x.lights}, {"time_ns", x.time_ns}});
        j.push_back(std::move(e));
    }
    return j;
}

}  // namespace litbench
