#pragma once
// The light-count charts' lines, from the cost model (cost_model.hpp) rather
// than a fit of their own: on a series of cases that differ only in their
// light count, the fragments F are the same, so a variant's model is the line
//   time = (a + b * F) + (c * F) * lights,
// with the 95% interval of the fitted time at each light count (the fit's
// covariance, not its terms' intervals alone: a and c are estimated
// together). Two lines cross where one variant overtakes the other, and the
// crossover is claimed only where the data show it: at the fewest and at the
// most measured light counts the two lines' intervals are apart, one below
// the other at the fewest and above it at the most (docs/statistics.md). A
// variant that compiles its light count in gets no line: its counts are
// several codes, which one line does not model (CostFit::light_count_in_code).
// Nor does one that culls lights per draw: the lights it shades are no line
// in those drawn.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/cost_model.hpp"

namespace litbench {

struct BandPoint {
    double lights = 0;
    FittedTime time;
};

struct SweepLine {
    std::string variant;
    double fixed_ns = 0;  // at no light
    double per_light_ns = 0, per_light_low = 0, per_light_high = 0;
    // The fitted time with its 95% interval at band_points light counts from
    // the fewest to the most measured, evenly spaced in log(1 + lights): as
    // on the chart's log axis, yet defined where a sweep starts at 0 lights.
    std::vector<BandPoint> band;
};
inline constexpr int band_points = 17;

struct SweepCrossover {
    std::string a, b;  // a is faster below `lights`, b above
    double lights = 0, time_ns = 0;
    // The light counts where the two lines' 95% intervals overlap, around
    // `lights`: where the data do not tell which variant is faster. This is
    // not a 95% interval of the crossing point (docs/statistics.md says why).
    double lights_low = 0, lights_high = 0;
};

struct LightSweep {
    std::string family, scene;
    std::map<std::string, std::string> axes;  // the other axes, fixed along the series
    double fewest_lights = 0, most_lights = 0;
    std::vector<SweepLine> lines;  // by variant
    std::vector<SweepCrossover> crossovers;  // by light count
};

// One per family, scene and values of the other axes whose cases span two or
// more light counts; a line for each variant with a per-fragment-light term.
std::vector<LightSweep> light_sweeps(const std::vector<CostFit>& fits, const std::vector<CaseResult>& cases);
nlohmann::json to_json(const std::vector<LightSweep>& sweeps);

}  // namespace litbench
