#pragma once
// Independent tasks over the machine's cores, for work that runs while
// nothing is being measured (reference shading, image encoding).
#include <cstddef>
#include <functional>

namespace litbench {

// Calls task(0) .. task(count - 1), each once, on up to one thread per core;
// returns when all have returned, rethrowing the first exception any threw.
void run_in_parallel(std::size_t count, const std::function<void(std::size_t)>& task);

}  // namespace litbench
