#pragma once
// Weighted least squares for the cost model's few terms (results/cost_model.hpp),
// solved by the singular value decomposition of the weighted design, so that
// a design whose columns are nearly collinear is found and refused rather
// than solved into coefficients of any size that cancel. (The normal
// equations square the design's condition number: at columns 1e-9 apart
// their matrix is singular to double precision, and its pivots are rounding.)
#include <optional>
#include <vector>

namespace litbench {

using Matrix = std::vector<std::vector<double>>;  // rows

struct LeastSquares {
    std::vector<double> beta;
    Matrix unscaled_covariance;  // (X'WX)^-1: times the residuals' scale, the coefficients' covariance
};

// The design is refused where its smallest singular value is under this
// share of its largest, with every column scaled to unit length first (so
// units do not count, only the angles between the columns): there the
// coefficients keep fewer than two of double's sixteen digits (the error of
// least squares grows with the condition number squared), and a sweep's
// regressors that close to collinear do not tell their terms apart anyway.
inline constexpr double least_squares_rank_tolerance = 1e-7;

// The beta minimising sum w_i (y_i - x_i beta)^2 over the rows of `x`;
// rows of weight 0 take no part. nullopt where the weighted design is short
// of full column rank by that tolerance, or a column is all zero.
std::optional<LeastSquares> weighted_least_squares(const Matrix& x, const std::vector<double>& y, const std::vector<double>& w);

}  // namespace litbench
