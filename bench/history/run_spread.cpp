#include "history/run_spread.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/core.h>

#include "measure/student_t.hpp"
#include "measure/statistics.hpp"

namespace litbench {
namespace {

std::vector<double> logs_of(std::span<const double> values) {
    std::vector<double> out;
    for (const double v : values)
        if (v > 0 && std::isfinite(v)) out.push_back(std::log(v));
    return out;
}

}  // namespace

RunSpread run_spread(std::span<const double> values) {
    const std::vector<double> logs = logs_of(values);
    if (logs.empty()) return {};
    const double middle = median(logs);
    std::vector<double> deviations;
    for (const double x : logs) deviations.push_back(std::abs(x - middle));
    return {.runs = logs.size(), .median = std::exp(middle), .spread = 1.4826 * median(deviations)};
}

double machine_event_threshold(double spread) { return std::max(3 * spread, 0.02); }

bool is_machine_event(double log_deviation, double spread) { return std::abs(log_deviation) > machine_event_threshold(spread); }

MachineState machine_state(double anchor_ns, std::span<const double> earlier_anchor_ns) {
    const std::size_t from = earlier_anchor_ns.size() > history_window ? earlier_anchor_ns.size() - history_window : 0;
    const RunSpread earlier = run_spread(earlier_anchor_ns.subspan(from));
    if (anchor_ns <= 0 || earlier.runs < min_history_runs) return {.anchor_ns = anchor_ns};
    const bool moved = is_machine_event(std::log(anchor_ns / earlier.median), earlier.spread);
    return {.runs = earlier.runs, .anchor_ns = anchor_ns, .median_ns = earlier.median, .spread = earlier.spread,
            .deviation = anchor_ns / earlier.median - 1, .anchor_differs = moved, .differs = moved};
}

double binomial_upper_tail(std::size_t n, std::size_t k, double p) {
    double tail = 0;
    for (std::size_t x = k; x <= n; ++x) {
        const double nx = static_cast<double>(n), xx = static_cast<double>(x);
        tail += std::exp(std::lgamma(nx + 1) - std::lgamma(xx + 1) - std::lgamma(nx - xx + 1) + xx * std::log(p) + (nx - xx) * std::log1p(-p));
    }
    return std::min(1.0, tail);
}

void judge_ratios(MachineState& state, std::size_t judged, std::size_t outside) {
    state.ratios_judged = judged, state.ratios_outside = outside;
    state.ratios_differ = judged > 0 && binomial_upper_tail(judged, outside, 0.05) < ratio_state_alpha;
    state.differs = state.anchor_differs || state.ratios_differ;
}

MachineHistory machine_history(std::span<const double> anchors) {
    MachineHistory out;
    std::size_t in_a_row = 0;
    for (std::size_t i = 0; i < anchors.size(); ++i) {
        out.states.push_back(machine_state(anchors[i], out.usual));
        in_a_row = out.states.back().differs ? in_a_row + 1 : 0;
        if (in_a_row == 0) out.usual.push_back(anchors[i]);
        else if (in_a_row == min_history_runs) out.usual.assign(anchors.begin() + static_cast<std::ptrdiff_t>(i + 1 - in_a_row), anchors.begin() + static_cast<std::ptrdiff_t>(i + 1));
    }
    return out;
}

std::string machine_state_line(const MachineState& s) {
    if (s.runs == 0) return "";
    std::string line = fmt::format("this machine ran the anchor {:.0f}% {} than its median over {} runs ({:.3f} ms against {:.3f} ms; spread {:.1f}%)",
                                   100 * std::abs(s.deviation), s.deviation >= 0 ? "slower" : "faster", s.runs, s.anchor_ns * 1e-6,
                                   s.median_ns * 1e-6, 100 * s.spread);
    if (s.ratios_judged > 0)
        line += fmt::format(", and {} of its {} ratios fell outside their 95% intervals over runs ({:.1f} expected)", s.ratios_outside,
                            s.ratios_judged, 0.05 * static_cast<double>(s.ratios_judged));
    return line;
}

nlohmann::json to_json(const MachineState& s) {
    return {{"runs", s.runs}, {"anchor_ns", s.anchor_ns}, {"median_ns", s.median_ns}, {"spread", s.spread},
            {"deviation", s.deviation}, {"ratios_judged", s.ratios_judged}, {"ratios_outside", s.ratios_outside},
            {"anchor_differs", s.anchor_differs}, {"ratios_differ", s.ratios_differ}, {"differs", s.differs}, {"line", machine_state_line(s)}};
}

std::optional<AcrossRuns> across_runs(std::span<const double> earlier_ratios) {
    const std::size_t from = earlier_ratios.size() > history_window ? earlier_ratios.size() - history_window : 0;
    const std::vector<double> logs = logs_of(earlier_ratios.subspan(from));
    if (logs.size() < min_history_runs) return std::nullopt;
    const Summary s = summarize(logs);
    const double n = static_cast<double>(logs.size());
    const double half = student_t_quantile(0.95, n - 1) * s.stddev * std::sqrt(1 + 1 / n);
    return AcrossRuns{.runs = static_cast<int>(logs.size()), .ratio = std::exp(s.mean), .low = std::exp(s.mean - half),
                      .high = std::exp(s.mean + half)};
}

}  // namespace litbench
