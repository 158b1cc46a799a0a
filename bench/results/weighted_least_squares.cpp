#include "results/weighted_least_squares.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace litbench {
namespace {

using Columns = std::vector<std::vector<double>>;

double dot(const std::vector<double>& a, const std::vector<double>& b) { return std::inner_product(a.begin(), a.end(), b.begin(), 0.0); }

// One rotation of the columns j and k of `a` (and of `v`) making them orthogonal.
void rotate(std::vector<double>& aj, std::vector<double>& ak, std::vector<double>& vj, std::vector<double>& vk) {
    const double alpha = dot(aj, aj), beta = dot(ak, ak), gamma = dot(aj, ak);
    const double zeta = (beta - alpha) / (2 * gamma);
    const double t = (zeta >= 0 ? 1.0 : -1.0) / (std::abs(zeta) + std::sqrt(1 + zeta * zeta));
    const double c = 1 / std::sqrt(1 + t * t), s = c * t;
    const auto turn = [&](std::vector<double>& x, std::vector<double>& y) {
        for (std::size_t i = 0; i < x.size(); ++i) {
            const double xi = x[i];
            x[i] = c * xi - s * y[i];
            y[i] = s * xi + c * y[i];
        }
    };
    turn(aj, ak);
    turn(vj, vk);
}

// One-sided Jacobi (Hestenes): `a`'s columns rotated until they are
// orthogonal, A V = U Sigma, with the rotations gathered in `v`'s columns.
// It finds small singular values to their own relative precision, which is
// what the rank test needs.
void orthogonalise(Columns& a, Columns& v) {
    constexpr int max_sweeps = 60;
    constexpr double orthogonal = 1e-15;
    for (int sweep = 0; sweep < max_sweeps; ++sweep) {
        bool rotated = false;
        for (std::size_t j = 0; j < a.size(); ++j)
            for (std::size_t k = j + 1; k < a.size(); ++k) {
                const double gamma = dot(a[j], a[k]);
                if (gamma == 0 || std::abs(gamma) <= orthogonal * std::sqrt(dot(a[j], a[j]) * dot(a[k], a[k]))) continue;
                rotate(a[j], a[k], v[j], v[k]);
                rotated = true;
            }
        if (!rotated) return;
    }
}

}  // namespace

std::optional<LeastSquares> weighted_least_squares(const Matrix& x, const std::vector<double>& y, const std::vector<double>& w) {
    const std::size_t n = x.size(), p = n == 0 ? 0 : x.front().size();
    // The weighted design by columns, each scaled to unit length.
    Columns a(p, std::vector<double>(n)), v(p, std::vector<double>(p, 0));
    std::vector<double> b(n), length(p);
    for (std::size_t i = 0; i < n; ++i) {
        const double root_w = std::sqrt(w[i]);
        b[i] = root_w * y[i];
        for (std::size_t j = 0; j < p; ++j) a[j][i] = root_w * x[i][j];
    }
    for (std::size_t j = 0; j < p; ++j) {
        length[j] = std::sqrt(dot(a[j], a[j]));
        if (!(length[j] > 0) || !std::isfinite(length[j])) return std::nullopt;
        for (double& e : a[j]) e /= length[j];
        v[j][j] = 1;
    }
    orthogonalise(a, v);
    std::vector<double> sigma(p);
    for (std::size_t j = 0; j < p; ++j) sigma[j] = std::sqrt(dot(a[j], a[j]));
    if (p == 0 || *std::ranges::min_element(sigma) < least_squares_rank_tolerance * *std::ranges::max_element(sigma))
        return std::nullopt;
    // beta = V Sigma^-1 U'b and (X'WX)^-1 = V Sigma^-2 V', both undoing the columns' scaling.
    LeastSquares s{std::vector<double>(p, 0), Matrix(p, std::vector<double>(p, 0))};
    for (std::size_t m = 0; m < p; ++m) {
        const double along = dot(a[m], b) / (sigma[m] * sigma[m]);  // U'b / sigma, with U's column a[m] / sigma
        for (std::size_t j = 0; j < p; ++j) {
            s.beta[j] += v[m][j] * along / length[j];
            for (std::size_t k = 0; k < p; ++k) s.unscaled_covariance[j][k] += v[m][j] * v[m][k] / (sigma[m] * sigma[m] * length[j] * length[k]);
        }
    }
    return s;
}

}  // namespace litbench
