// parseNumbers: what the command line accepts for --up, --intrinsics and camera vectors.
#include <gtest/gtest.h>

#include "arsurf/core/parse.h"

namespace arsurf::core {
namespace {

TEST(ParseNumbers, ExactlyTheCountAsked) {
  const auto v = parseNumbers("0,-1,0.5", 3);
  ASSERT_TRUE(v.has_value());
  EXPECT_EQ(*v, (std::vector<double>{0.0, -1.0, 0.5}));
  EXPECT_TRUE(parseNumbers("+1,2e-3,3", 3).has_value());
  EXPECT_FALSE(parseNumbers("1,2", 3));
  EXPECT_FALSE(parseNumbers("1,2,3,4", 3));
}

TEST(ParseNumbers, RefusesAnythingButNumbers) {
  for (const char* bad : {"", ",", "1,,3", "1,2,", "a,b,c", "1,2,3x", " 1,2,3", "nan,0,0", "inf,0,0", "1e999,0,0"})
    EXPECT_FALSE(parseNumbers(bad, 3)) << "'" << bad << "'";
}

TEST(ParseVector3, ThreeNumbersAsAVectorOrNothing) {
  EXPECT_EQ(parseVector3("0.5,-1,2"), Eigen::Vector3f(0.5f, -1.0f, 2.0f));
  EXPECT_FALSE(parseVector3("1,2"));
  EXPECT_FALSE(parseVector3("1,2,nan"));
}

}  // namespace
}  // namespace arsurf::core
