#pragma once
// GL_TIME_ELAPSED queries in a ring: a batch's result is collected once
// GL_QUERY_RESULT_AVAILABLE says so, frames later, so timing never stalls the
// pipeline. Only when every query is still in flight does begin() wait for
// the oldest (counted in stalls()); its result is kept for the next poll().
#include <cstdint>
#include <deque>
#include <vector>

#include "gl/objects.hpp"

namespace litbench {

class TimerQueryRing {
public:
    explicit TimerQueryRing(std::size_t size = 4);

    void begin();
    void end();
    // Results that are ready, oldest first, in ns. Never waits.
    std::vector<std::uint64_t> poll();
    // Every outstanding result, waiting for the GPU.
    std::vector<std::uint64_t> drain();
    std::size_t stalls() const { return stalls_; }

private:
    std::uint64_t take_oldest();

    std::vector<GlQuery> queries_;
    std::deque<std::size_t> in_flight_;
    std::vector<std::size_t> free_;
    std::vector<std::uint64_t> collected_;  // taken while stalling, not yet polled
    std::size_t stalls_ = 0;
    std::size_t active_ = 0;
};

}  // namespace litbench
