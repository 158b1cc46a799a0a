#pragma once
// A hash that names content: shard membership, cache keys, source hashes.
#include <cstdint>
#include <string_view>

namespace litbench {

// FNV-1a, 64-bit: fixed by its definition, so a hash is the same on every
// build, platform and standard library (std::hash is not).
std::uint64_t fnv1a_64(std::string_view bytes);

}  // namespace litbench
