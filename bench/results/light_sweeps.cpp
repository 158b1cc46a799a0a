#include "results/light_sweeps.hpp"

#include <algorithm>
#include <cmath>
#include <optional>
#include <tuple>

#include "spec/axis.hpp"

namespace litbench {
namespace {

using SeriesKey = std::tuple<std::string, std::string, std::map<std::string, std::string>>;  // family, scene, other axes

// A line while its sweep is built: the fit it comes from gives its interval
// at any light count (the line has no light culling, so its light fragments
// are its fragments times the lights).
struct FittedLine {
    SweepLine line;
    const CostFit* fit;
    double fragments;
    FittedTime at(double lights) const { return fitted_time(*fit, fragments, fragments * lights); }
};

std::vector<BandPoint> band_of(const FittedLine& l, double fewest, double most) {
    std::vector<BandPoint> band;
    for (int k = 0; k < band_points; ++k) {
        const double share = static_cast<double>(k) / (band_points - 1);
        const double lights = k == band_points - 1 ? most : (1 + fewest) * std::pow((1 + most) / (1 + fewest), share) - 1;
        band.push_back({lights, l.at(lights)});
    }
    return band;
}

std::optional<FittedLine> line_of(const CostFit& fit, double fragments, double fewest, double most) {
    const CostTerm* per_light = fit.term(CostTermKind::per_fragment_light);
    if (!per_light || fit.light_count_in_code || fit.light_culling != LightCulling::none) return std::nullopt;
    FittedLine l{{.variant = fit.variant, .fixed_ns = fit.term(CostTermKind::fixed)->value}, &fit, fragments};
    if (const CostTerm* per_fragment = fit.term(CostTermKind::per_fragment)) l.line.fixed_ns += per_fragment->value * fragments;
    l.line.per_light_ns = per_light->value * fragments;
    l.line.per_light_low = per_light->low * fragments, l.line.per_light_high = per_light->high * fragments;
    l.line.band = band_of(l, fewest, most);
    return l;
}

// p's 95% interval wholly below q's at `lights`: there the data say p is faster.
bool below(const FittedLine& p, const FittedLine& q, double lights) { return p.at(lights).high < q.at(lights).low; }

// The edge of the light counts where `apart` holds, between `inside` (where
// it does) and `outside` (where it does not). Those counts are one interval:
// apart is D(L) > H(L), D the lines' difference (linear in L) and H the sum
// of their intervals' half-widths (each t times the norm of an affine map of
// L, so convex); D - H is concave, and where it is positive is an interval.
// So bisection finds its one edge.
template <class Apart>
double edge(const Apart& apart, double inside, double outside) {
    for (int i = 0; i < 60; ++i) {
        const double middle = (inside + outside) / 2;
        (apart(middle) ? inside : outside) = middle;
    }
    return (inside + outside) / 2;
}

// p below q at the fewest lights and above it at the most, both beyond their
// intervals; nullopt otherwise, even where the fitted lines cross in between:
// there the crossing may be the fits' noise.
std::optional<SweepCrossover> crossover_of(const FittedLine& p, const FittedLine& q, double fewest, double most) {
    if (!below(p, q, fewest) || !below(q, p, most)) return std::nullopt;
    const double lights = (q.line.fixed_ns - p.line.fixed_ns) / (p.line.per_light_ns - q.line.per_light_ns);
    return SweepCrossover{p.line.variant, q.line.variant, lights, p.at(lights).ns,
                          edge([&](double l) { return below(p, q, l); }, fewest, lights),
                          edge([&](double l) { return below(q, p, l); }, most, lights)};
}

void find_crossovers(LightSweep& sweep, const std::vector<FittedLine>& lines) {
    for (std::size_t i = 0; i < lines.size(); ++i)
        for (std::size_t j = i + 1; j < lines.size(); ++j) {
            auto found = crossover_of(lines[i], lines[j], sweep.fewest_lights, sweep.most_lights);
            if (!found) found = crossover_of(lines[j], lines[i], sweep.fewest_lights, sweep.most_lights);
            if (found) sweep.crossovers.push_back(*found);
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
        std::vector<FittedLine> lines;
        for (const CostFit& fit : fits) {
            const auto member = std::ranges::find(members, fit.variant, &CaseResult::variant);
            if (fit.family != sweep.family || fit.scene != sweep.scene || member == members.end() || !(*member)->counts) continue;
            const auto fragments = static_cast<double>((*member)->counts->fragment_invocations);
            if (auto line = line_of(fit, fragments, sweep.fewest_lights, sweep.most_lights)) lines.push_back(std::move(*line));
        }
        find_crossovers(sweep, lines);
        for (FittedLine& l : lines) sweep.lines.push_back(std::move(l.line));
        if (!sweep.lines.empty()) out.push_back(std::move(sweep));
    }
    return out;
}

nlohmann::json to_json(const std::vector<LightSweep>& sweeps) {
    nlohmann::json j = nlohmann::json::array();
    for (const LightSweep& s : sweeps) {
        nlohmann::json e = {{"family", s.family}, {"scene", s.scene}, {"axes", s.axes}, {"fewest_lights", s.fewest_lights},
                            {"most_lights", s.most_lights}, {"lines", nlohmann::json::array()}, {"crossovers", nlohmann::json::array()}};
        for (const SweepLine& l : s.lines) {
            nlohmann::json band = nlohmann::json::array();
            for (const BandPoint& p : l.band) band.push_back({{"lights", p.lights}, {"ns", p.time.ns}, {"low", p.time.low}, {"high", p.time.high}});
            e["lines"].push_back({{"variant", l.variant}, {"fixed_ns", l.fixed_ns}, {"per_light_ns", l.per_light_ns},
                                  {"per_light_low", l.per_light_low}, {"per_light_high", l.per_light_high}, {"band", band}});
        }
        for (const SweepCrossover& x : s.crossovers)
            e["crossovers"].push_back({{"a", x.a}, {"b", x.b}, {"lights", x.lights}, {"time_ns", x.time_ns},
                                       {"lights_low", x.lights_low}, {"lights_high", x.lights_high}});
        j.push_back(std::move(e));
    }
    return j;
}

}  // namespace litbench
