#pragma once
// The light-count charts' lines, from the cost model (cost_model.hpp) rather
// than a fit of their own: on a series of cases that differ only in their
// light count, the fragments F are the same, so a variant's model is the line
//   time = (a + b * F) + (c * F) * lights,
// its slope's interval c's scaled by F. Where two variants' lines cross
// inside the measured light counts, one overtakes the other. A variant that
// compiles its light count in gets no line: its counts are several codes,
// which one line does not model (CostFit::light_count_in_code). Nor does one
// that culls lights per draw: the lights it shades are no line in those drawn.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "results/cost_model.hpp"

namespace litbench {

struct SweepLine {
    std::string variant;
    double fixed_ns = 0;  // at no light
    double per_light_ns = 0, per_light_low = 0, per_light_high = 0;
    double at(double lights) const { return fixed_ns + per_light_ns * lights; }
};

struct SweepCrossover {
    std::string a, b;  // a is faster below `lights`, b above
    double lights = 0, time_ns = 0;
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
