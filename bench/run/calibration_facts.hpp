#pragma once
// What the measurement decided before it sampled, and on what evidence, kept
// for the results' context ("calibration"): the device's timer check, the
// anchor's work per frame, and each group's clock and work. A reader of a
// fast GPU's results sees which cases were raised to escape submission and
// which never escaped it.
#include <map>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "measure/case_work.hpp"
#include "measure/gpu_sensors.hpp"
#include "measure/timer_calibration.hpp"
#include "target/render_target.hpp"

namespace litbench {

// The GPU's readings around one visit's sampling of a group.
struct VisitClocks {
    std::string group;
    int visit = 0;
    GpuReading before, after;
    double frames = 0;       // drawn in the visit's measured batches, every member and the anchor
    bool throttled = false;  // either reading below 75% of the default clock
    std::optional<double> energy_per_frame_j;  // where the device counts energy
};
VisitClocks visit_clocks(std::string group, int visit, const GpuReading& before, const GpuReading& after, double frames);

struct CalibrationFacts {
    std::optional<TimerCalibration> device;  // unset on a software renderer: no calibration runs there
    CaseWork anchor;
    std::map<std::string, GroupPlan> groups;  // by group id, decided on each group's first visit
    std::string sensor;                       // where the GPU's clocks came from; empty: nowhere
    // What the measured frames draw into (RGBA8 on a GPU: render_target.hpp);
    // the scored frame is always RGBA32F.
    ColourFormat timing_target = ColourFormat::rgba32f;
    std::vector<VisitClocks> visits;
};

nlohmann::json to_json(const CalibrationFacts& facts);

// The ids of the groups whose plan says `what`, and of those with a throttled visit.
std::vector<std::string> groups_where(const CalibrationFacts& facts, bool (*what)(const GroupPlan&));
std::vector<std::string> throttled_groups(const CalibrationFacts& facts);
// What a reader must know before trusting a GPU's numbers, a line each:
// groups submission-bound, groups not shading-bound, groups throttled.
std::vector<std::string> calibration_warnings(const CalibrationFacts& facts);

}  // namespace litbench
