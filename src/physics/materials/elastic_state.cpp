#include "physics/materials/elastic_state.hpp"

#include <cmath>

namespace otm {

namespace {

// g(value_1) n1 (x) n1 + g(value_2) n2 (x) n2 in plane, g(zz) out of plane.
template <class Function>
SymTensor isotropic_function(const SymTensor& s, Function g) {
  const PrincipalPlane p = principal_plane(s);
  const double g1 = g(p.value1), g2 = g(p.value2);
  const double c = p.cos, sn = p.sin;
  return {g1 * c * c + g2 * sn * sn, g1 * sn * sn + g2 * c * c, g(s.zz), (g1 - g2) * c * sn};
}

}  // namespace

SymTensor push_forward_elastic_b(const Tensor2& f, const SymTensor& b) {
  // (f b) first, then (f b) f^T.
  const double ax = f.xx * b.xx + f.xy * b.xy, axy = f.xx * b.xy + f.xy * b.yy;
  const double ayx = f.yx * b.xx + f.yy * b.xy, ay = f.yx * b.xy + f.yy * b.yy;
  return {ax * f.xx + axy * f.xy, ayx * f.yx + ay * f.yy, b.zz, ax * f.yx + axy * f.yy};
}

SymTensor log_strain_of_b(const SymTensor& b) {
  return isotropic_function(b, [](double v) { return 0.5 * std::log(v); });
}

SymTensor b_of_log_strain(const SymTensor& eps) {
  return isotropic_function(eps, [](double v) { return std::exp(2.0 * v); });
}

}  // namespace otm
