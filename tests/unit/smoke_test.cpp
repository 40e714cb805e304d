#include <gtest/gtest.h>
#include "sandwall/core/vec3.hpp"
TEST(Vec3, Cross) { EXPECT_EQ(sandwall::cross({1,0,0},{0,1,0}), (sandwall::Vec3{0,0,1})); }
