#pragma once
// "Did you mean": the known name closest to a mistyped one.
#include <optional>
#include <string>
#include <vector>

namespace litbench {

// The name in `known` fewest single-character edits (insertions, deletions,
// substitutions, swaps of neighbours) from
// `typed`, when that is at most a third of its length (at least 1, at most 3):
// "rnu" finds "run", "lecture" finds nothing among unrelated names.
std::optional<std::string> nearest(const std::string& typed, const std::vector<std::string>& known);

// "; did you mean 'run'?" or "".
std::string did_you_mean(const std::string& typed, const std::vector<std::string>& known);

}  // namespace litbench
