#include "diag/suggest.h"

#include <gtest/gtest.h>

namespace stylc {

TEST(Suggest, FindsTyposButNotStrangers) {
  const std::vector<std::string> keys = {"behavior", "color_map", "value_map", "opacity", "blend"};
  EXPECT_EQ(closest_match("colour_map", keys), "color_map");
  EXPECT_EQ(closest_match("behaviour", keys), "behavior");
  EXPECT_EQ(closest_match("opactiy", keys), "opacity");  // transposition
  EXPECT_EQ(closest_match("Blend", keys), "blend");      // case only
  EXPECT_EQ(closest_match("zzz", keys), std::nullopt);
  EXPECT_EQ(closest_match("blend", keys), std::nullopt);  // exact: nothing to suggest
  EXPECT_EQ(closest_match(std::string(1000, 'a'), keys), std::nullopt);
}

}  // namespace stylc
