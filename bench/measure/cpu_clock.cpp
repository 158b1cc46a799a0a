#include "measure/cpu_clock.hpp"

#include <chrono>
#include <mutex>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/core.h>

#include "core/error.hpp"
#include "draw/render_case.hpp"

namespace litbench {
namespace {

class CaptureReporter : public benchmark::BenchmarkReporter {
public:
    bool ReportContext(const Context&) override { return true; }
    void ReportRuns(const std::vector<Run>& runs) override { runs_.insert(runs_.end(), runs.begin(), runs.end()); }
    const std::vector<Run>& runs() const { return runs_; }

private:
    std::vector<Run> runs_;
};

// Initialize parses (and consumes) Google Benchmark's own flags; litbench
// parses its CLI with CLI11. Every flag is passed explicitly, once: a flag
// left at its default is read from the environment (BENCHMARK_FILTER=x made
// every run fail, BENCHMARK_OUT writes a file).
void initialise_google_benchmark() {
    static std::once_flag once;
    std::call_once(once, [] {
        static const char* const flags[] = {
            "litbench", "--benchmark_filter=.", "--benchmark_list_tests=false", "--benchmark_repetitions=1",
            "--benchmark_enable_random_interleaving=false", "--benchmark_min_warmup_time=0",
            "--benchmark_report_aggregates_only=false", "--benchmark_display_aggregates_only=false",
            "--benchmark_format=console", "--benchmark_out=", "--benchmark_out_format=json", "--benchmark_color=false",
            "--benchmark_counters_tabular=false", "--benchmark_perf_counters=", "--benchmark_time_unit=ns", "--v=0"};
        std::vector<char*> argv;
        for (const char* flag : flags) argv.push_back(const_cast<char*>(flag));
        argv.push_back(nullptr);
        int argc = static_cast<int>(std::size(flags));
        benchmark::Initialize(&argc, argv.data());
        // Initialize keeps what it does not know: a flag this version lacks.
        if (argc != 1) throw DeviceError(fmt::format("Google Benchmark does not know the flag {}", argv[1]));
    });
}

}  // namespace

CpuClock::CpuClock(double min_time_s) : min_time_s_(min_time_s) { initialise_google_benchmark(); }

CpuTiming CpuClock::measure(const std::string& name, const CaseRenderer& renderer) const {
    using steady = std::chrono::steady_clock;
    double submit_ns = 0;
    std::int64_t frames = 0;
    benchmark::ClearRegisteredBenchmarks();
    benchmark::RegisterBenchmark(name.c_str(),
                                 [&](benchmark::State& state) {
                                     submit_ns = 0;
                                     frames = 0;
                                     for (auto _ : state) {
                                         const auto start = steady::now();
                                         renderer.draw_batch(1);
                                         submit_ns += std::chrono::duration<double, std::nano>(steady::now() - start).count();
                                         glFinish();
                                         ++frames;
                                     }
                                 })
        ->UseRealTime()
        ->MinTime(min_time_s_)
        ->Unit(benchmark::kNanosecond);
    CaptureReporter reporter;
    const auto start = steady::now();
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::ClearRegisteredBenchmarks();
    if (reporter.runs().empty() || reporter.runs().back().error_occurred)
        throw DeviceError("Google Benchmark produced no run for " + name);
    const auto& run = reporter.runs().back();
    return {run.GetAdjustedRealTime(), run.GetAdjustedCPUTime(), frames > 0 ? submit_ns / static_cast<double>(frames) : 0,
            static_cast<std::int64_t>(run.iterations), std::chrono::duration<double>(steady::now() - start).count()};
}

}  // namespace litbench
