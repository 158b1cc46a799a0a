#include "view/recent_mean.hpp"

namespace litbench::view {

void RecentMean::forget_before(double now_s) {
    while (!samples_.empty() && samples_.front().first < now_s - span_s_) samples_.pop_front();
}

void RecentMean::add(double now_s, double value) {
    samples_.emplace_back(now_s, value);
    forget_before(now_s);
}

std::optional<double> RecentMean::mean(double now_s) {
    forget_before(now_s);
    if (samples_.empty()) return std::nullopt;
    double sum = 0;
    for (const auto& [time, value] : samples_) sum += value;
    return sum / static_cast<double>(samples_.size());
}

}  // namespace litbench::view
