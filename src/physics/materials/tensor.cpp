#include "physics/materials/tensor.hpp"

#include <cmath>

namespace otm {

PrincipalPlane principal_plane(const SymTensor& s) {
  const double mean = 0.5 * (s.xx + s.yy);
  const double half_diff = 0.5 * (s.xx - s.yy);
  const double radius = std::hypot(half_diff, s.xy);
  PrincipalPlane p{mean + radius, mean - radius, 1.0, 0.0};
  if (radius > 0.0) {
    const double angle = 0.5 * std::atan2(s.xy, half_diff);
    p.cos = std::cos(angle);
    p.sin = std::sin(angle);
  }
  return p;
}

}  // namespace otm
