#pragma once
// What earlier runs of this machine say about this one. A run is one sample
// of the machine's state (its clocks, its neighbours, its caches): inside a
// run every interval is conditional on it, so only runs compared with runs
// show how far the state moves, and whether this run's was unusual.
#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "results/run_results.hpp"

namespace litbench {

// How many earlier runs a machine's state and a case's ratio are judged
// against: recent enough to be the same machine, enough to have a spread.
inline constexpr std::size_t history_window = 20;
inline constexpr std::size_t min_history_runs = 3;

// The middle of positive values over runs and their spread, on the log scale:
// 1.4826 * MAD of the logs, which a past machine event does not inflate
// (the 13% slower run of issue 27 among two quiet ones keeps it at 1.6%).
struct RunSpread {
    std::size_t runs = 0;
    double median = 0;  // of the values themselves
    double spread = 0;  // a relative standard deviation
};
RunSpread run_spread(std::span<const double> values);

// How far two machine states must be apart to be called different: three
// spreads of the machine's history, and never under 2% (two quiet runs here
// ran the anchor 1.6% apart).
double machine_event_threshold(double spread);
bool is_machine_event(double log_deviation, double spread);

// This run's anchor time against the device's earlier runs of the same
// anchor, and its ratios against their intervals over earlier runs.
struct MachineState {
    std::size_t runs = 0;  // 0: fewer than min_history_runs earlier runs
    double anchor_ns = 0, median_ns = 0, spread = 0;
    double deviation = 0;  // anchor_ns / median_ns - 1
    std::size_t ratios_judged = 0, ratios_outside = 0;
    bool anchor_differs = false, ratios_differ = false;
    bool differs = false;  // either
};
// The second sentinel: identical code responds alike to the machine, and so
// can the anchor and a run's shaders, but not always. With a CPU-bound process
// beside a main-job run here, the anchor ran 5% faster than its median over 4
// runs (within their 4.7% spread) while 25 of its 124 ratios fell outside
// their 95% intervals over runs, where about 6 are expected. So a run whose
// ratios fall outside more often than 5% allows (binomial upper tail under
// 1%) is in a machine state of its own, whatever its anchor says.
inline constexpr double ratio_state_alpha = 0.01;
void judge_ratios(MachineState& state, std::size_t judged, std::size_t outside);
// P(X >= k) for X ~ Binomial(n, p).
double binomial_upper_tail(std::size_t n, std::size_t k, double p);
MachineState machine_state(double anchor_ns, std::span<const double> earlier_anchor_ns);
// A device's anchor times in run order, each run judged against the usual
// state before it: the earlier runs that were not machine events themselves,
// so a busy stretch does not become the yardstick (two of six runs 54% slower
// had put the median between the two states). Three events in a row are a
// new state, not an event: the usual state restarts from them.
struct MachineHistory {
    std::vector<MachineState> states;  // one per run
    std::vector<double> usual;         // the anchors the next run is judged against
};
MachineHistory machine_history(std::span<const double> anchors_in_order);
// "this machine ran the anchor 13% slower than its median over 8 runs (spread 1.6%)"
std::string machine_state_line(const MachineState& state);
nlohmann::json to_json(const MachineState& state);

// A case's ratio over earlier runs: their geometric mean and the 95%
// prediction interval of one more run's ratio, a t interval on the log
// ratios with runs - 1 degrees of freedom widened by sqrt(1 + 1/runs)
// (docs/history.md says why a prediction interval). Nothing below
// min_history_runs ratios.
std::optional<AcrossRuns> across_runs(std::span<const double> earlier_ratios);

}  // namespace litbench
