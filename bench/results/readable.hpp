#pragma once
#include <string>

namespace litbench {

// Three significant figures, powers of ten outside [0.001, 10^6) ("5.22×10^-7"):
// every number litbench writes for a reader, in the terminal, summary.md and report.html.
std::string readable(double value);

}  // namespace litbench
