#pragma once
// Splitting a sweep's cases over several machines or CI jobs. A case belongs
// to a shard by a hash of its id, not by its position in the sweep, so adding
// or removing a case never moves the others: results of unchanged cases stay
// comparable shard by shard.
#include <cstdint>
#include <string>
#include <string_view>

namespace litbench {

// index is 0-based: 0 <= index < count.
struct Shard {
    int index = 0;
    int count = 1;
};

// "i/n" with a 1-based i, 1 <= i <= n, as in CI matrices ("1/4" .. "4/4");
// "2/4" is Shard{.index = 1, .count = 4}. Digits only: no sign, no spaces.
// InputError naming the text otherwise.
Shard parse_shard(const std::string& text);

// FNV-1a, 64-bit: fixed by its definition, so an id's shard is the same on
// every build, platform and standard library (std::hash is not).
std::uint64_t fnv1a_64(std::string_view bytes);

// fnv1a_64(case_id) % count == index.
bool in_shard(const Shard& shard, const std::string& case_id);

}  // namespace litbench
