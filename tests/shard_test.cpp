#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "sweep/shard.hpp"

using namespace litbench;

namespace {

// Shaped like sweep case ids: variant, then axis values.
std::vector<std::string> case_ids() {
    std::vector<std::string> ids;
    for (int i = 0; i < 1000; ++i) {
        ids.push_back("multilight/ssbo?lights=" + std::to_string(1 << (i % 10)) + "&size=" + std::to_string(i));
    }
    return ids;
}

}  // namespace

TEST(Shard, ParsesOneBasedIndexIntoZeroBased) {
    const Shard first = parse_shard("1/4");
    EXPECT_EQ(first.index, 0);
    EXPECT_EQ(first.count, 4);
    const Shard last = parse_shard("4/4");
    EXPECT_EQ(last.index, 3);
    EXPECT_EQ(last.count, 4);
    const Shard whole = parse_shard("1/1");
    EXPECT_EQ(whole.index, 0);
    EXPECT_EQ(whole.count, 1);
}

TEST(Shard, MalformedTextIsAnInputErrorNamingIt) {
    for (const std::string bad : {"5/4", "a/b", "0/0", "0/4", "", "4", "1/", "/4", "1/4/2", " 1/4", "1/4 ", "-1/4",
                                  "+1/4", "1/-4", "1.0/4", "99999999999/99999999999"}) {
        try {
            parse_shard(bad);
            ADD_FAILURE() << "accepted '" << bad << "'";
        } catch (const InputError& e) {
            EXPECT_NE(std::string(e.what()).find("shard '" + bad + "'"), std::string::npos) << e.what();
        }
    }
    try {
        parse_shard("5/4");
    } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("from 1 to 4"), std::string::npos) << e.what();
    }
}

// Published FNV-1a 64 test vectors: the hash, and so every shard, is fixed.
TEST(Shard, HashIsFnv1a64) {
    EXPECT_EQ(fnv1a_64(""), 0xcbf29ce484222325ULL);
    EXPECT_EQ(fnv1a_64("a"), 0xaf63dc4c8601ec8cULL);
    EXPECT_EQ(fnv1a_64("foobar"), 0x85944171f73967e8ULL);
}

TEST(Shard, EveryCaseIsInExactlyOneShard) {
    const auto ids = case_ids();
    for (const int count : {1, 2, 3, 7}) {
        std::vector<int> sizes(static_cast<std::size_t>(count));
        for (const auto& id : ids) {
            int owners = 0;
            for (int index = 0; index < count; ++index) {
                if (in_shard({.index = index, .count = count}, id)) {
                    ++owners;
                    ++sizes[static_cast<std::size_t>(index)];
                }
            }
            EXPECT_EQ(owners, 1) << id << " over " << count << " shards";
        }
        // Loose: a fair split of 1000 varies by about sqrt(1000 / count).
        for (const int size : sizes) {
            EXPECT_GT(size, 1000 / count * 3 / 4) << count << " shards";
            EXPECT_LT(size, 1000 / count * 5 / 4 + 1) << count << " shards";
        }
    }
}

TEST(Shard, AssignmentIsStableAcrossCalls) {
    const auto ids = case_ids();
    const Shard shard = parse_shard("3/7");
    std::vector<bool> first;
    for (const auto& id : ids) first.push_back(in_shard(shard, id));
    for (std::size_t i = 0; i < ids.size(); ++i) {
        EXPECT_EQ(in_shard(shard, ids[i]), first[i]) << ids[i];
    }
    // Pinned, so that a change of hash (which would reshuffle every sweep) fails here:
    // FNV-1a 64 of "multilight/ssbo" is 0xa5a51d2d69fcb292, 3 mod 7 and 2 mod 4 (Python).
    EXPECT_EQ(fnv1a_64("multilight/ssbo"), 0xa5a51d2d69fcb292ULL);
    EXPECT_TRUE(in_shard(parse_shard("4/7"), "multilight/ssbo"));
    EXPECT_TRUE(in_shard(parse_shard("3/4"), "multilight/ssbo"));
}
