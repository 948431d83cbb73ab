#include "stylc/std140.h"

#include <gtest/gtest.h>

namespace stylc {

TEST(Std140, ScalarsPackIntoTheTailOfAVec3) {
  BlockLayout l = layout_std140({{"a", GlslType::Vec3}, {"b", GlslType::Float}, {"c", GlslType::Vec2}, {"d", GlslType::Vec4}});
  EXPECT_EQ(l.members[0].offset, 0);
  EXPECT_EQ(l.members[1].offset, 12);
  EXPECT_EQ(l.members[2].offset, 16);
  EXPECT_EQ(l.members[3].offset, 32);
  EXPECT_EQ(l.size, 48);
}

TEST(Std140, Vec3AfterAScalarIsAlignedTo16) {
  BlockLayout l = layout_std140({{"f", GlslType::Float}, {"v", GlslType::Vec3}, {"g", GlslType::Float}});
  EXPECT_EQ(l.members[1].offset, 16);
  EXPECT_EQ(l.members[2].offset, 28);
  EXPECT_EQ(l.size, 32);
}

TEST(Std140, ArraysStrideLikeVec4AndMatricesAreFourColumns) {
  BlockLayout l = layout_std140({{"f", GlslType::Float}, {"arr", GlslType::Float, 3}, {"x", GlslType::Float},
                                 {"m", GlslType::Mat4}, {"v2", GlslType::Vec2}});
  EXPECT_EQ(l.members[1].offset, 16);
  EXPECT_EQ(l.members[1].size, 48);
  EXPECT_EQ(l.members[2].offset, 64);
  EXPECT_EQ(l.members[3].offset, 80);
  EXPECT_EQ(l.members[4].offset, 144);
  EXPECT_EQ(l.size, 160);
}

TEST(Std140, EmptyAndScalarBlocks) {
  EXPECT_EQ(layout_std140({}).size, 0);
  EXPECT_EQ(layout_std140({{"s", GlslType::Float}}).size, 16);
}

}  // namespace stylc
