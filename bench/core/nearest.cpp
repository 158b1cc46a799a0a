#include "core/nearest.hpp"

#include <algorithm>
#include <vector>

namespace litbench {
namespace {

// Optimal string alignment: insertions, deletions, substitutions and swaps of
// two neighbours ("rnu" for "run") each cost one.
std::size_t edit_distance(const std::string& a, const std::string& b) {
    std::vector<std::vector<std::size_t>> d(a.size() + 1, std::vector<std::size_t>(b.size() + 1));
    for (std::size_t i = 0; i <= a.size(); ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= b.size(); ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i)
        for (std::size_t j = 1; j <= b.size(); ++j) {
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + (a[i - 1] != b[j - 1])});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    return d[a.size()][b.size()];
}

}  // namespace

std::optional<std::string> nearest(const std::string& typed, const std::vector<std::string>& known) {
    const std::size_t allowed = std::clamp<std::size_t>(typed.size() / 3, 1, 3);
    std::optional<std::string> best;
    std::size_t best_distance = allowed + 1;
    for (const std::string& name : known)
        if (const std::size_t d = edit_distance(typed, name); d < best_distance) best = name, best_distance = d;
    return best;
}

std::string did_you_mean(const std::string& typed, const std::vector<std::string>& known) {
    const auto near = nearest(typed, known);
    return near ? "; did you mean '" + *near + "'?" : "";
}

}  // namespace litbench
