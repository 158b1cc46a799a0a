#pragma once
// The second, independent clock: Google Benchmark's own loop around a frame
// with the GPU finished (glFinish), as real time per frame, plus the CPU cost
// of submitting a frame (the draw calls alone) as a counter. Google Benchmark
// keeps a global registry, so one CpuClock at a time registers, runs and
// clears a single benchmark per call.
#include <cstdint>
#include <string>

namespace litbench {

class CaseRenderer;

struct CpuTiming {
    double wall_ns_per_frame = 0;    // Google Benchmark real_time: submit + GPU + glFinish round trip
    double cpu_ns_per_frame = 0;     // process CPU time (includes a software rasteriser's threads)
    double submit_ns_per_frame = 0;  // draw calls only, before glFinish
    std::int64_t iterations = 0;
    double elapsed_s = 0;
};

class CpuClock {
public:
    explicit CpuClock(double min_time_s);
    CpuTiming measure(const std::string& name, const CaseRenderer& renderer) const;

private:
    double min_time_s_;
};

}  // namespace litbench
