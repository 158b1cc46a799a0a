#include "cli/progress_line.hpp"

#include <unistd.h>

#include <fmt/core.h>

namespace litbench::cli {

ProgressLine::ProgressLine() : tty_(::isatty(STDERR_FILENO)), start_(std::chrono::steady_clock::now()) {}

void ProgressLine::operator()(std::size_t done, std::size_t total, const std::string& current) const {
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double eta = done > 0 ? elapsed * static_cast<double>(total - done) / static_cast<double>(done) : 0;
    if (!tty_) {
        // A CI log has no bar to watch: each line carries the estimate the bar would show.
        if (!current.empty())
            fmt::print(stderr, "[{}/{}] {} ({:.0f} s elapsed, ETA {})\n", done, total, current, elapsed,
                       done > 0 ? fmt::format("{:.0f} s", eta) : std::string("after the first group"));
        return;
    }
    const int width = 24;
    const int filled = total ? static_cast<int>(width * done / total) : width;
    fmt::print(stderr, "\r\033[K[{:=<{}}{: <{}}] {}/{} steps  {:.0f}s  ETA {:.0f}s  {}", "", filled, "", width - filled, done, total,
               elapsed, eta, current);
    if (current.empty()) fmt::print(stderr, "\r\033[K");
}

}  // namespace litbench::cli
