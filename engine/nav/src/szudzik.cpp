#include "arsurf/nav/szudzik.h"

#include <cmath>

namespace arsurf::nav {
namespace {

__extension__ typedef unsigned __int128 u128;  // cubes of 64-bit values

std::uint64_t icbrt(std::uint64_t v) {
  auto m = static_cast<std::uint64_t>(std::cbrt(static_cast<double>(v)));
  while (m > 0 && u128(m) * m * m > v) --m;
  while (u128(m + 1) * (m + 1) * (m + 1) <= v) ++m;
  return m;
}

std::uint64_t isqrt(std::uint64_t v) {
  auto s = static_cast<std::uint64_t>(std::sqrt(static_cast<double>(v)));
  while (s > 0 && u128(s) * s > v) --s;
  while (u128(s + 1) * (s + 1) <= v) ++s;
  return s;
}

}  // namespace

// Shell m holds the keys [m³, (m + 1)³): first the faces z < m, each z a strip of 2m + 1 keys (x = m with y < m,
// then y = m with x = 0..m); then the face z = m, a 2-D Szudzik square over (y, x).
Eigen::Matrix<std::int64_t, 3, 1> unszudzik3(std::uint64_t key) {
  const std::uint64_t m = icbrt(key);
  const std::uint64_t r = key - m * m * m;
  std::uint64_t x = 0, y = 0, z = 0;
  if (r < m * (2 * m + 1)) {
    z = r / (2 * m + 1);
    const std::uint64_t s = r % (2 * m + 1);
    if (s < m) {
      x = m, y = s;
    } else {
      y = m, x = s - m;
    }
  } else {
    z = m;
    const std::uint64_t q = r - m * (2 * m + 1);
    const std::uint64_t s = isqrt(q);
    if (q - s * s < s) {
      y = q - s * s, x = s;  // y < x: q = x² + y
    } else {
      y = s, x = q - s * s - s;  // y ≥ x: q = y² + x + y
    }
  }
  return {szudzikUnfold(x), szudzikUnfold(y), szudzikUnfold(z)};
}

}  // namespace arsurf::nav
