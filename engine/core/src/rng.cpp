// Rng: the non-inline parts.
#include "arsurf/core/rng.h"

#include <cmath>
#include <numbers>

namespace arsurf::core {

double Rng::normal() {
  if (hasSpare_) {
    hasSpare_ = false;
    return spare_;
  }
  double u1 = uniform();
  while (u1 <= 0.0) u1 = uniform();
  const double r = std::sqrt(-2.0 * std::log(u1));
  const double a = 2.0 * std::numbers::pi * uniform();
  spare_ = r * std::sin(a);
  hasSpare_ = true;
  return r * std::cos(a);
}

}  // namespace arsurf::core
