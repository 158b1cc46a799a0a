#pragma once
// Results as a run on one device would write them, with the truth known:
// the history's and compare's tests build their runs from these.
#include <string>

#include "results/run_results.hpp"

namespace litbench::testing {

struct SyntheticRun {
    int index = 0;                // makes the run's date, so each run is a new one to the history
    double anchor_ns = 5e6;       // the machine's state
    double member_ratio = 0.8;    // f/member@s over f/base@s
    double base_anchor = 2;       // f/base@s's time over the anchor's
    std::string member_hash = "m", base_hash = "b", anchor_hash = "anchor";
    unsigned seed = 1;            // of the blocks' noise
};

// Family f with a baseline and one member on scene s, two visits of paired blocks.
RunResults synthetic_run(const SyntheticRun& run);

}  // namespace litbench::testing
