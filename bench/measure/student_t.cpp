#include "measure/student_t.hpp"

#include <cmath>
#include <initializer_list>

namespace litbench {
namespace {

// The continued fraction of the incomplete beta, evaluated by Lentz's method.
double beta_continued_fraction(double a, double b, double x) {
    constexpr double tiny = 1e-300, epsilon = 1e-14;
    double c = 1, d = 1 - (a + b) * x / (a + 1);
    d = 1 / (std::abs(d) < tiny ? tiny : d);
    double h = d;
    for (int m = 1; m <= 300; ++m) {
        for (const double numerator : {m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
                                       -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))}) {
            d = 1 + numerator * d;
            d = 1 / (std::abs(d) < tiny ? tiny : d);
            c = 1 + numerator / c;
            if (std::abs(c) < tiny) c = tiny;
            h *= d * c;
        }
        if (std::abs(d * c - 1) < epsilon) break;
    }
    return h;
}

double regularized_incomplete_beta(double a, double b, double x) {
    if (x <= 0) return 0;
    if (x >= 1) return 1;
    const double front = std::exp(std::lgamma(a + b) - std::lgamma(a) - std::lgamma(b) + a * std::log(x) + b * std::log1p(-x));
    // The fraction converges fast below the mean; above it, by symmetry.
    if (x < (a + 1) / (a + b + 2)) return front * beta_continued_fraction(a, b, x) / a;
    return 1 - front * beta_continued_fraction(b, a, 1 - x) / b;
}

}  // namespace

double student_t_two_sided_p(double t, double df) {
    if (!std::isfinite(t)) return 0;
    return regularized_incomplete_beta(df / 2, 0.5, df / (df + t * t));
}

double student_t_quantile(double confidence, double df) {
    const double alpha = 1 - confidence;
    double low = 0, high = 1;
    while (student_t_two_sided_p(high, df) > alpha) high *= 2;
    for (int i = 0; i < 100 && high - low > 1e-10 * high; ++i) {
        const double mid = (low + high) / 2;
        (student_t_two_sided_p(mid, df) > alpha ? low : high) = mid;
    }
    return (low + high) / 2;
}

}  // namespace litbench
