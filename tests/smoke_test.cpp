#include <gtest/gtest.h>

#include "test_support.hpp"

TEST(Smoke, ContextOpens) { EXPECT_GE(litbench::testing::context().info().major, 4); }
