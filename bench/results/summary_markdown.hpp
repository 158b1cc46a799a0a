#pragma once
// summary.md: the run's analysis (run_analysis.hpp) rendered as Markdown,
// then one table per group in the sweep's order.
#include <string>

#include "results/run_results.hpp"

namespace litbench {

// The findings, warnings and A/A line, the group tables and the cost model;
// a snapshot without an analysis has the group tables alone.
std::string summary_markdown(const RunResults& results);
std::string group_tables_markdown(const RunResults& results);

// The terminal's end of a run: the findings, their legend, the warnings, the
// clock and the machine's state, what was reused, and the A/A line, one a line.
std::string run_end_text(const RunResults& results);

}  // namespace litbench
