#include "sweep/shard.hpp"

#include <cassert>
#include <charconv>
#include <optional>

#include "core/error.hpp"

namespace litbench {
namespace {

// from_chars alone would accept "-1" and stop quietly at trailing junk.
std::optional<int> parse_count(std::string_view digits) {
    if (digits.empty() || digits.front() < '0' || digits.front() > '9') {
        return std::nullopt;
    }
    int value = 0;
    const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
    if (error != std::errc() || end != digits.data() + digits.size()) {
        return std::nullopt;
    }
    return value;
}

}  // namespace

Shard parse_shard(const std::string& text) {
    const std::string where = "shard '" + text + "': ";
    const auto slash = text.find('/');
    if (slash == std::string::npos) {
        throw InputError(where + "expected i/n, such as 1/4");
    }
    const auto index = parse_count(std::string_view(text).substr(0, slash));
    const auto count = parse_count(std::string_view(text).substr(slash + 1));
    if (!index || !count) {
        throw InputError(where + "expected i/n with whole numbers, such as 1/4");
    }
    if (*count < 1) {
        throw InputError(where + "the shard count must be at least 1");
    }
    if (*index < 1 || *index > *count) {
        throw InputError(where + "the shard number must be from 1 to " + std::to_string(*count) +
                         " (shards count from 1)");
    }
    return Shard{.index = *index - 1, .count = *count};
}

std::uint64_t fnv1a_64(std::string_view bytes) {
    std::uint64_t hash = 0xcbf29ce484222325ULL;
    for (const char c : bytes) {
        hash ^= static_cast<unsigned char>(c);
        hash *= 0x100000001b3ULL;
    }
    return hash;
}

bool in_shard(const Shard& shard, const std::string& case_id) {
    assert(shard.count >= 1 && shard.index >= 0 && shard.index < shard.count);
    return fnv1a_64(case_id) % static_cast<std::uint64_t>(shard.count) == static_cast<std::uint64_t>(shard.index);
}

}  // namespace litbench
