#pragma once
// A long run's progress on stderr: a bar with the steps done and the time
// left on a terminal; on a log (CI), one line per step with the same estimate.
#include <chrono>
#include <cstddef>
#include <string>

namespace litbench::cli {

class ProgressLine {
public:
    ProgressLine();
    void operator()(std::size_t done, std::size_t total, const std::string& current) const;

private:
    bool tty_;
    std::chrono::steady_clock::time_point start_;
};

}  // namespace litbench::cli
