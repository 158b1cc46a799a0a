#include "measure/timer_query_ring.hpp"

namespace litbench {

TimerQueryRing::TimerQueryRing(std::size_t size) {
    for (std::size_t i = 0; i < size; ++i) {
        queries_.push_back(generate<GlQuery>(glGenQueries));
        free_.push_back(size - 1 - i);
    }
}

std::uint64_t TimerQueryRing::take_oldest() {
    const std::size_t index = in_flight_.front();
    in_flight_.pop_front();
    GLuint64 ns = 0;
    glGetQueryObjectui64v(queries_[index].id(), GL_QUERY_RESULT, &ns);
    free_.push_back(index);
    return ns;
}

void TimerQueryRing::begin() {
    if (free_.empty()) {
        ++stalls_;
        collected_.push_back(take_oldest());
    }
    active_ = free_.back();
    free_.pop_back();
    glBeginQuery(GL_TIME_ELAPSED, queries_[active_].id());
}

void TimerQueryRing::end() {
    glEndQuery(GL_TIME_ELAPSED);
    in_flight_.push_back(active_);
}

std::vector<std::uint64_t> TimerQueryRing::poll() {
    std::vector<std::uint64_t> ready = std::move(collected_);
    collected_.clear();
    while (!in_flight_.empty()) {
        GLint available = GL_FALSE;
        glGetQueryObjectiv(queries_[in_flight_.front()].id(), GL_QUERY_RESULT_AVAILABLE, &available);
        if (!available) break;
        ready.push_back(take_oldest());
    }
    return ready;
}

std::vector<std::uint64_t> TimerQueryRing::drain() {
    std::vector<std::uint64_t> rest = std::move(collected_);
    collected_.clear();
    while (!in_flight_.empty()) rest.push_back(take_oldest());
    return rest;
}

}  // namespace litbench
