#include "history/change_points.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <optional>

#include "measure/student_t.hpp"

namespace litbench {
namespace {

// At most three regressors: level, step, machine.
constexpr std::size_t max_terms = 3;
using Row = std::array<double, max_terms>;

// Solves the k x k system a x = b by Gauss-Jordan with partial pivoting; nothing when singular.
std::optional<Row> solve(std::array<Row, max_terms> a, Row b, std::size_t k) {
    for (std::size_t col = 0; col < k; ++col) {
        std::size_t pivot = col;
        for (std::size_t r = col + 1; r < k; ++r)
            if (std::abs(a[r][col]) > std::abs(a[pivot][col])) pivot = r;
        if (std::abs(a[pivot][col]) < 1e-12) return std::nullopt;
        std::swap(a[col], a[pivot]), std::swap(b[col], b[pivot]);
        for (std::size_t r = 0; r < k; ++r) {
            if (r == col) continue;
            const double f = a[r][col] / a[col][col];
            for (std::size_t c = col; c < k; ++c) a[r][c] -= f * a[col][c];
            b[r] -= f * b[col];
        }
    }
    Row x{};
    for (std::size_t i = 0; i < k; ++i) x[i] = b[i] / a[i][i];
    return x;
}

struct StepFit {
    double step = 0, t = 0, df = 0;
};

// Ordinary least squares of y on (1, [i >= split], machine): the step's
// coefficient and its t statistic.
std::optional<StepFit> fit_step(std::span<const double> y, std::span<const double> machine, std::size_t split) {
    const std::size_t k = machine.empty() ? 2 : 3, n = y.size();
    if (n <= k) return std::nullopt;
    std::array<Row, max_terms> xtx{};
    Row xty{};
    const auto row = [&](std::size_t i) { return Row{1.0, i >= split ? 1.0 : 0.0, machine.empty() ? 0.0 : machine[i]}; };
    for (std::size_t i = 0; i < n; ++i) {
        const Row x = row(i);
        for (std::size_t a = 0; a < k; ++a) {
            xty[a] += x[a] * y[i];
            for (std::size_t b = 0; b < k; ++b) xtx[a][b] += x[a] * x[b];
        }
    }
    const auto beta = solve(xtx, xty, k);
    const auto step_variance = solve(xtx, Row{0.0, 1.0, 0.0}, k);  // the step's entry of (X'X)^-1
    if (!beta || !step_variance) return std::nullopt;
    double residual = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const Row x = row(i);
        double fitted = 0;
        for (std::size_t a = 0; a < k; ++a) fitted += x[a] * (*beta)[a];
        residual += (y[i] - fitted) * (y[i] - fitted);
    }
    const double df = static_cast<double>(n - k);
    const double se = std::sqrt(std::max(residual / df, 1e-24) * (*step_variance)[1]);
    return StepFit{.step = (*beta)[1], .t = (*beta)[1] / se, .df = df};
}

// A machine deviation that never varies is the level itself: fitting it too would be singular.
bool varies(std::span<const double> machine) {
    return machine.size() > 1 && std::ranges::max(machine) - std::ranges::min(machine) > 1e-9;
}

void search(std::span<const double> y, std::span<const double> machine, std::size_t offset, const ChangeSettings& s,
            std::vector<ChangePoint>& found) {
    if (y.size() < 2 * s.min_segment) return;
    const std::span<const double> m = varies(machine) ? machine : std::span<const double>();
    std::optional<StepFit> best;
    std::size_t best_split = 0, tried = 0;
    for (std::size_t split = s.min_segment; split + s.min_segment <= y.size(); ++split) {
        const auto fit = fit_step(y, m, split);
        if (!fit) continue;
        ++tried;
        if (!best || std::abs(fit->t) > std::abs(best->t)) best = fit, best_split = split;
    }
    if (!best) return;
    const double p = std::min(1.0, student_t_two_sided_p(best->t, best->df) * static_cast<double>(tried));
    if (p >= s.alpha) return;
    found.push_back({.index = offset + best_split, .size = std::expm1(best->step), .confidence = 1 - p});
    const auto left = [&](std::span<const double> v) { return v.empty() ? v : v.first(best_split); };
    const auto right = [&](std::span<const double> v) { return v.empty() ? v : v.subspan(best_split); };
    search(left(y), left(machine), offset, s, found);
    search(right(y), right(machine), offset + best_split, s, found);
}

}  // namespace

std::vector<ChangePoint> find_change_points(std::span<const double> log_values, std::span<const double> log_machine,
                                            const ChangeSettings& settings) {
    std::vector<ChangePoint> found;
    search(log_values, log_machine.size() == log_values.size() ? log_machine : std::span<const double>(), 0, settings, found);
    std::ranges::sort(found, {}, &ChangePoint::index);
    return found;
}

}  // namespace litbench
