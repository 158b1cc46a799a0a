#pragma once
// Robust statistics for timing samples. Frame timings are skewed and
// heavy-tailed (preemption, clock changes), so everything here is built on
// medians and ranks rather than on means and normality. Every function throws
// InputError on an empty or non-finite sample set, except the _of_sorted forms,
// whose callers keep checked samples and which only assert.
#include <cstddef>
#include <limits>
#include <span>
#include <vector>

namespace litbench {

struct Summary {
    double median = 0, mean = 0, min = 0, max = 0;
    double stddev = 0;  // sample standard deviation (n - 1); 0 for one sample
    std::size_t count = 0;
};
Summary summarize(std::span<const double> samples);

double median(std::span<const double> samples);
// The same for a caller that keeps its samples sorted (the stopping rule), so
// that adding one sample does not cost a sort.
double median_of_sorted(std::span<const double> sorted);

struct Interval {
    double low = 0, high = 0;
};

// Distribution-free confidence interval of the median: [x(k), x(n-k+1)]
// (1-based order statistics) with the largest k whose coverage, from the
// Binomial(n, 1/2) count of samples below the median, is at least
// `confidence`. The binomial is summed exactly up to n = 60; above that k
// comes from the continuity-corrected normal approximation, which picks the
// exact k almost always and is never narrower. Below
// median_ci_min_samples(confidence) samples (6 at 95%) even [x(1), x(n)]
// covers less than asked; then {min, max} is returned anyway, and its true
// coverage is only 1 - 2^(1-n).
Interval median_confidence_interval(std::span<const double> samples, double confidence = 0.95);
Interval median_confidence_interval_of_sorted(std::span<const double> sorted, double confidence = 0.95);
// InputError naming `what` unless 0 < confidence < 1.
void check_confidence(double confidence, const char* what);

// The smallest n for which an order-statistic interval reaches `confidence`.
std::size_t median_ci_min_samples(double confidence = 0.95);

// (high - low) / 2 / |median|; infinite when the median is 0, because no
// relative precision can be claimed then.
double relative_half_width(const Interval& ci, double median);

// Samples kept sorted as they arrive, for a rule that asks for the precision
// of their median after every one: adding costs O(n), with no sort.
class SortedSamples {
public:
    // InputError on a non-finite sample.
    void add(double sample);
    std::size_t size() const { return sorted_.size(); }
    double median() const { return median_of_sorted(sorted_); }
    // The relative half-width of the median's interval (from {min, max}
    // below median_ci_min_samples(confidence), as median_confidence_interval).
    double noise(double confidence = 0.95) const;

private:
    std::vector<double> sorted_;
};

// Indices of samples with |x - median| > k * 1.4826 * MAD (1.4826 scales the
// MAD to a standard deviation for normal data). When more than half of the
// samples are equal the MAD is 0 and every sample that differs is reported:
// against a spread of zero, any difference is unusual.
std::vector<std::size_t> mad_outliers(std::span<const double> samples, double k = 3.0);

// Median of the second half over median of the first half, minus 1: 0.03 means
// the second half ran 3% slower (thermal throttling, a background job). With
// an odd count the middle sample belongs to neither half. Needs two samples.
double drift(std::span<const double> samples_in_order);

// A set of samples taken in clusters: the visits of one run, each a stretch
// of rounds measured at a different time with freshly allocated GL objects.
// Samples within a visit share its conditions (code placement, buffer
// layout, the machine's state then), so they are not independent, and an
// interval must treat the visit as the unit (Kalibera and Jones, "Rigorous
// benchmarking in reasonable time", ISMM 2013).
using Clusters = std::vector<std::vector<double>>;

// Every cluster's samples in one set, cluster by cluster.
std::vector<double> pooled(const Clusters& clusters);

// `values` split by `cluster_of` (0-based, any order); empty clusters dropped.
Clusters split_by_cluster(std::span<const double> values, std::span<const int> cluster_of);

// The estimate of a clustered set of positive values (times, ratios): with
// one cluster its median; with K >= 2 the geometric mean of the K clusters'
// medians, every visit weighing the same however many samples it holds.
// Visits stop on their own noise, so a visit that is off (a layout that made
// identical code 20% faster for a whole visit was seen) runs to its timeout
// and holds the most samples; pooled, it would outvote the others.
double clustered_center(const Clusters& clusters);

// That estimate with its interval (docs/statistics.md says why this one):
//   K = 1   the distribution-free order-statistic interval of the median
//           above; the one visit's conditions are all it can see.
//   K >= 2  a t interval on the visits' log medians with K - 1 degrees of
//           freedom: mean +- t(K - 1) s / sqrt(K). Each visit's median
//           carries its visit's effect and its blocks' noise, so their
//           spread estimates both at once, whatever their mix. At K = 3 it
//           covers 95% where a two-level bootstrap covered 77-90% once visits
//           disagree, at 1.95 times the width of an interval that knew the
//           variances (1.25 at K = 6): the price of three visits.
// Below median_ci_min_samples(confidence) values with one cluster there is
// no interval: [0, infinity] (a case that timed out after a few slow frames).
// InputError on an empty set or a value that is not positive and finite.
// log_se and df keep the estimate's spread on the log scale, for an interval
// at another confidence (interval_at; an equivalence test asks for 90%): K =
// 1: the order-statistic interval's log width over 2 x 1.96 (McKean and
// Schrader's standard error of a median, 1984) with n - 1 degrees of
// freedom; K >= 2: s / sqrt(K) with K - 1. log_se is infinite where there is
// no interval, as it is by default.
struct Estimate {
    double value = 0;
    Interval ci;
    double log_se = std::numeric_limits<double>::infinity(), df = 0;
};
Estimate clustered_median(const Clusters& clusters, double confidence = 0.95);
// The estimate's interval at `confidence`, from its log_se and df.
Interval interval_at(const Estimate& estimate, double confidence);

// The fewest visits K', from `from` to `most`, at which an estimate whose
// visits spread by `visit_sd` on the log scale (log_se x sqrt(K) over its K
// visits) would have a t interval at `confidence` of log half-width under
// `half_width`: t(K' - 1) visit_sd / sqrt(K') < half_width, the spread assumed
// to stay what was measured. 0 where no K' up to `most` would.
int visits_for_half_width(double visit_sd, double half_width, double confidence, int from, int most);

// a's estimate over b's, for two independent clustered sets (two runs, or two
// members measured apart): the difference of their log estimates, its
// standard error from theirs, a t interval with Welch-Satterthwaite degrees
// of freedom; [0, infinity] when either set has no interval. A ratio is an
// estimate like any other.
using Ratio = Estimate;
Ratio clustered_median_ratio(const Clusters& a, const Clusters& b, double confidence = 0.95);

// The two-sided p-value of "the ratio is 1" from the same t model: the
// smallest 1 - confidence at which clustered_median_ratio's interval
// excludes 1; 1 where there is no interval.
double clustered_ratio_p_value(const Clusters& a, const Clusters& b);

// Two-sided Mann-Whitney U test, normal approximation with tie and continuity
// corrections; matches scipy.stats.mannwhitneyu(a, b, method="asymptotic",
// use_continuity=True): u is U of a (the number of pairs with a > b, ties
// counting one half). When every sample is tied p is 1, as in scipy.
struct RankTest {
    double u = 0;
    double p_value = 1;
};
RankTest mann_whitney_u(std::span<const double> a, std::span<const double> b);

}  // namespace litbench
