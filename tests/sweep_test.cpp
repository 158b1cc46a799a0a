// expand_sweep (sweep/sweep.hpp): a catalogue, a device's limits and the
// options become the run's cases. The limits are the least any OpenGL 4.3
// context offers, not a context's: what the sweep does with them is the
// same on every driver, and no test here needs a device.
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "core/error.hpp"
#include "gl/context.hpp"
#include "shipped_data.hpp"
#include "sweep/sweep.hpp"

using namespace litbench;
namespace lt = litbench::testing;

TEST(Sweep, ShardsPartitionTheProductExactlyOnce) {
    SweepOptions all;
    all.width = 64, all.height = 48;
    const Sweep full = expand_sweep(lt::catalogue(), gl43_minimum_limits, all);
    ASSERT_GT(full.cases.size(), 40u);
    std::multiset<std::string> seen;
    for (int i = 0; i < 3; ++i) {
        SweepOptions part = all;
        part.shard = {i, 3};
        for (const auto& c : expand_sweep(lt::catalogue(), gl43_minimum_limits, part).cases) seen.insert(c.id);
    }
    ASSERT_EQ(seen.size(), full.cases.size());
    for (const auto& c : full.cases) EXPECT_EQ(seen.count(c.id), 1u) << c.id;
}

// A UBO of 16 KiB (the minimum) holds 146 lights of 112 bytes: 1 and 3 fit,
// 100000 are skipped for capacity.
TEST(Sweep, AxesOverridesAndCapacitySkips) {
    SweepOptions o;
    o.filter = "^multilight/ubo@";
    o.axes["lights"] = {"1", "3", "100000"};
    const Sweep s = expand_sweep(lt::catalogue(), gl43_minimum_limits, o);
    ASSERT_EQ(s.cases.size(), 2u);
    EXPECT_EQ(s.cases[0].id, "multilight/ubo@multilight/lights=1");
    EXPECT_EQ(*s.cases[1].request.light_count, 3);
    ASSERT_EQ(s.skipped.size(), 1u);
    EXPECT_NE(s.skipped[0].reason.find("capacity"), std::string::npos) << s.skipped[0].reason;
    o.axes = {{"lightz", {"1"}}};
    EXPECT_THROW(expand_sweep(lt::catalogue(), gl43_minimum_limits, o), InputError);
}
