#pragma once
// The mean of the samples of the last `span` seconds: what the title shows,
// so a change of variant or light count reads as a change within a second.
#include <deque>
#include <optional>
#include <utility>

namespace litbench::view {

class RecentMean {
public:
    explicit RecentMean(double span_s = 1.0) : span_s_(span_s) {}

    void add(double now_s, double value);
    std::optional<double> mean(double now_s);  // empty: nothing within the span

private:
    void forget_before(double now_s);

    double span_s_;
    std::deque<std::pair<double, double>> samples_;  // time, value
};

}  // namespace litbench::view
