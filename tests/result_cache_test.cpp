// The result cache (results/result_cache.hpp): what its key holds, and a
// second identical run reusing what the first measured unless --force.
#include <functional>
#include <string>
#include <utility>

#include <gtest/gtest.h>

#include "results/result_cache.hpp"
#include "results/run_results.hpp"
#include "test_support.hpp"

using namespace litbench;
namespace lt = litbench::testing;

TEST(ResultCache, KeysChangeWithSourceDriverSettingsAndLitbench) {
    const CacheKeyInputs base{"vertex", "fragment", "scene", "a@s/lights=2", 800, 600, "llvmpipe|4.5 Mesa 22.3.6", "0.01|10|5", "0.1.0|abc123"};
    const std::string key = cache_key(base);
    EXPECT_EQ(key, cache_key(base));
    const std::pair<std::function<void(CacheKeyInputs&)>, const char*> changes[] = {
        {[](CacheKeyInputs& k) { k.fragment_source += " "; }, "shader source"},
        {[](CacheKeyInputs& k) { k.device = "llvmpipe|4.5 Mesa 23.0.0"; }, "driver"},
        {[](CacheKeyInputs& k) { k.settings = "0.02|10|5"; }, "setting"},
        {[](CacheKeyInputs& k) { k.scene_text = "scene "; }, "scene file"},
        {[](CacheKeyInputs& k) { k.litbench = "0.1.0|def456"; }, "another build of the measuring code"}};
    for (const auto& [change, what] : changes) {
        CacheKeyInputs changed = base;
        change(changed);
        EXPECT_NE(cache_key(changed), key) << what;
    }
}

// What was reused is read from results.json; the console's "N of N reused"
// is run_end_test.cpp's.
TEST(ResultCache, SecondIdenticalRunReusesAndForceMeasuresAgain) {
    const auto folder = lt::temporary_folder("cache");
    const std::string args = "run --filter '^spot/(cos|acos)@' --size 64x48 --cpu-min-time 0.01 --no-chart --cache " +
                             (folder / "cache").string() + " --out ";
    ASSERT_EQ(lt::run_litbench(args + (folder / "first").string()).exit_code, 0);
    const auto second = lt::run_litbench(args + (folder / "second").string());
    ASSERT_EQ(second.exit_code, 0) << second.output;
    const RunResults first = read_results(folder / "first"), again = read_results(folder / "second");
    ASSERT_EQ(again.cases.size(), 2u);
    for (std::size_t i = 0; i < 2; ++i) {
        EXPECT_TRUE(again.cases[i].reused) << again.cases[i].id;
        EXPECT_EQ(again.cases[i].measured_at, first.cases[i].measured_at) << "a reused number keeps when it was measured";
        EXPECT_EQ(again.cases[i].samples_ns, first.cases[i].samples_ns);
    }
    ASSERT_EQ(lt::run_litbench(args + (folder / "forced").string() + " --force").exit_code, 0);
    for (const auto& c : read_results(folder / "forced").cases) EXPECT_FALSE(c.reused) << c.id;
}
