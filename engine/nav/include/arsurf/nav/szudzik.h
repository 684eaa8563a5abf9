// The 3-D Szudzik pairing (docs/method.md §7, after Szudzik's "elegant pairing" extended to three numbers by
// D. Mauro): integer voxel coordinates → one 64-bit key, a bijection, so the key alone identifies a voxel in a hash
// set.
//
// Each signed coordinate is first folded onto the naturals, v ≥ 0 ? 2v : −2v − 1 (0, −1, 1, −2, … → 0, 1, 2, 3, …).
// For folded (x, y, z) with m = max(x, y, z), the keys of the shell max = m are exactly [m³, (m + 1)³), so the key
// of any point of the cube [0, M]³ is below (M + 1)³. In 64 bits that is exact for M ≤ 2,642,244 ((M + 1)³ − 1 ≤
// 2⁶⁴ − 1; M = 2,642,245 overflows), that is signed coordinates in [−1,321,122, 1,321,122] on every axis: at 5 cm
// voxels, ±66 km. Coordinates outside that range have no key (inSzudzikRange says so; voxelize refuses them).
#pragma once

#include <cstdint>

#include <Eigen/Core>

namespace arsurf::nav {

inline constexpr std::int64_t kSzudzikMaxCoord = 1321122;  // |coordinate| bound of the exact range, inclusive

constexpr std::uint64_t szudzikFold(std::int64_t v) {
  return v >= 0 ? 2 * static_cast<std::uint64_t>(v) : 2 * static_cast<std::uint64_t>(-(v + 1)) + 1;
}
constexpr std::int64_t szudzikUnfold(std::uint64_t f) {
  return (f & 1u) ? -static_cast<std::int64_t>(f >> 1) - 1 : static_cast<std::int64_t>(f >> 1);
}

constexpr bool inSzudzikRange(std::int64_t x, std::int64_t y, std::int64_t z) {
  auto ok = [](std::int64_t v) { return v >= -kSzudzikMaxCoord && v <= kSzudzikMaxCoord; };
  return ok(x) && ok(y) && ok(z);
}

// The key of (x, y, z); all three must be inSzudzikRange.
constexpr std::uint64_t szudzik3(std::int64_t sx, std::int64_t sy, std::int64_t sz) {
  const std::uint64_t x = szudzikFold(sx), y = szudzikFold(sy), z = szudzikFold(sz);
  const std::uint64_t m = x > y ? (x > z ? x : z) : (y > z ? y : z);
  std::uint64_t h = m * m * m + 2 * m * z + z;
  if (m == z) {
    const std::uint64_t mxy = x > y ? x : y;
    h += mxy * mxy;
  }
  h += y >= x ? x + y : y;
  return h;
}
inline std::uint64_t szudzik3(const Eigen::Vector3i& c) { return szudzik3(c.x(), c.y(), c.z()); }

// The inverse: the coordinates of a key (any key below (2,642,245)³, i.e. any key szudzik3 returns).
Eigen::Matrix<std::int64_t, 3, 1> unszudzik3(std::uint64_t key);

}  // namespace arsurf::nav
