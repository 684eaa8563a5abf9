// The Szudzik key: a bijection on its stated range (every key distinct, decoded back to its coordinates), including
// negative coordinates and the range's extreme corners, and the range is as large as 64 bits allow.
#include <gtest/gtest.h>

#include <limits>
#include <unordered_set>

#include "arsurf/nav/szudzik.h"

namespace arsurf::nav {
namespace {

TEST(Szudzik, FoldsNegativesOntoTheNaturals) {
  EXPECT_EQ(szudzikFold(0), 0u);
  EXPECT_EQ(szudzikFold(-1), 1u);
  EXPECT_EQ(szudzikFold(1), 2u);
  EXPECT_EQ(szudzikFold(-2), 3u);
  for (std::int64_t v = -1000; v <= 1000; ++v) EXPECT_EQ(szudzikUnfold(szudzikFold(v)), v);
}

TEST(Szudzik, EveryVoxelOfACubeAroundTheOriginHasItsOwnKeyAndDecodesBack) {
  constexpr int r = 20;  // 41³ = 68,921 voxels, a third of them with a negative coordinate or more
  std::unordered_set<std::uint64_t> keys;
  for (int x = -r; x <= r; ++x)
    for (int y = -r; y <= r; ++y)
      for (int z = -r; z <= r; ++z) {
        const std::uint64_t k = szudzik3(x, y, z);
        EXPECT_TRUE(keys.insert(k).second) << x << "," << y << "," << z;
        EXPECT_EQ(unszudzik3(k), (Eigen::Matrix<std::int64_t, 3, 1>(x, y, z)));
      }
  EXPECT_EQ(keys.size(), 41u * 41u * 41u);
}

TEST(Szudzik, TheKeysOfTheFoldedCubeAreExactlyTheFirstNCubed) {
  // Folded coordinates in [0, M]³ map onto [0, (M + 1)³): a bijection, no key skipped. M = 29 ↔ signed [−15, 14].
  constexpr std::uint64_t m = 29;
  std::vector<std::uint8_t> seen((m + 1) * (m + 1) * (m + 1), 0);
  for (int x = -15; x <= 14; ++x)
    for (int y = -15; y <= 14; ++y)
      for (int z = -15; z <= 14; ++z) {
        const std::uint64_t k = szudzik3(x, y, z);
        ASSERT_LT(k, seen.size());
        ++seen[k];
      }
  for (std::uint8_t s : seen) ASSERT_EQ(s, 1);
}

TEST(Szudzik, TheStatedRangeIsExactInSixtyFourBits) {
  const std::int64_t m = kSzudzikMaxCoord;
  // The corners of the range, all eight sign combinations, decode back.
  for (std::int64_t sx : {-m, m})
    for (std::int64_t sy : {-m, m})
      for (std::int64_t sz : {-m, m}) {
        ASSERT_TRUE(inSzudzikRange(sx, sy, sz));
        EXPECT_EQ(unszudzik3(szudzik3(sx, sy, sz)), (Eigen::Matrix<std::int64_t, 3, 1>(sx, sy, sz)));
      }
  // The largest folded value in range is 2m = 2,642,244 and its shell's last key is (2m + 1)³ − 1 ≤ 2⁶⁴ − 1; one
  // more (folded 2,642,245, i.e. −m − 1) would need (2m + 2)³ − 1, which is past 2⁶⁴ − 1: the range is tight.
  __extension__ typedef unsigned __int128 u128;
  const u128 last = u128(2 * m + 1) * u128(2 * m + 1) * u128(2 * m + 1) - 1;
  const u128 beyond = u128(2 * m + 2) * u128(2 * m + 2) * u128(2 * m + 2) - 1;
  EXPECT_LE(last, u128(std::numeric_limits<std::uint64_t>::max()));
  EXPECT_GT(beyond, u128(std::numeric_limits<std::uint64_t>::max()));
  EXPECT_EQ(szudzik3(m, m, m), static_cast<std::uint64_t>(last)) << "(m, m, m) folds to the shell's last corner";
  EXPECT_FALSE(inSzudzikRange(-m - 1, 0, 0));
  EXPECT_FALSE(inSzudzikRange(0, m + 1, 0));
}

}  // namespace
}  // namespace arsurf::nav
