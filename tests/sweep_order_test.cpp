// Every listing of a sweep's groups in the sweep's numeric order
// (results/sweep_order.hpp): summary.md's group tables here, the findings in
// findings_test.cpp.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "results/run_results.hpp"
#include "results/summary_markdown.hpp"
#include "results/sweep_order.hpp"

using namespace litbench;

namespace {

CaseResult member_of(const std::string& family, const std::string& scene, const std::string& lights, const std::string& variant) {
    CaseResult c{.variant = family + "/" + variant, .family = family, .scene = scene, .axes = {{"lights", lights}}};
    c.group = family + "@" + scene + "/lights=" + lights;
    c.id = c.variant + "@" + scene + "/lights=" + lights;
    c.baseline = family + "/base@" + scene + "/lights=" + lights;
    c.median_ns = c.ci_low_ns = c.ci_high_ns = 1e6;
    return c;
}

}  // namespace

TEST(SweepOrder, AxisValuesCompareAsNumbers) {
    EXPECT_TRUE(axis_value_less("8", "32"));
    EXPECT_FALSE(axis_value_less("32", "8"));
    EXPECT_TRUE(axis_value_less("32x24", "128x96"));
    EXPECT_TRUE(axis_value_less("eye", "world")) << "text without numbers sorts as text";
}

TEST(SweepOrder, GroupsComeByFamilySceneAndAxisValuesTheirMembersAsStored) {
    RunResults results;
    for (const char* lights : {"32", "1", "8"})  // the order a run measured them in
        for (const char* variant : {"base", "other"}) results.cases.push_back(member_of("multilight", "lightfield", lights, variant));
    results.cases.push_back(member_of("directional", "directional", "1", "base"));
    const auto groups = groups_in_sweep_order(results.cases);
    std::vector<std::string> order;
    for (const auto& group : groups) order.push_back(group.front()->group);
    EXPECT_EQ(order, (std::vector<std::string>{"directional@directional/lights=1", "multilight@lightfield/lights=1",
                                               "multilight@lightfield/lights=8", "multilight@lightfield/lights=32"}));
    EXPECT_EQ(groups[1].size(), 2u);
    EXPECT_EQ(groups[1][0]->variant, "multilight/base") << "members keep their stored order";

    const std::string md = group_tables_markdown(results);
    const auto at = [&md](const std::string& heading) { return md.find("### " + heading + "\n"); };
    ASSERT_NE(at("multilight@lightfield/lights=1"), std::string::npos) << md;
    EXPECT_LT(at("multilight@lightfield/lights=1"), at("multilight@lightfield/lights=8")) << md;
    EXPECT_LT(at("multilight@lightfield/lights=8"), at("multilight@lightfield/lights=32")) << md;
}
