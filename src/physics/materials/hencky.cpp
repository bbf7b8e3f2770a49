#include "physics/materials/hencky.hpp"

#include <cmath>

namespace otm {

SymTensor log_strain(const Tensor2& F) {
  const PrincipalPlane b = principal_plane(left_cauchy_green(F));
  const double e1 = 0.5 * std::log(b.value1), e2 = 0.5 * std::log(b.value2);
  const double c = b.cos, s = b.sin;
  return {e1 * c * c + e2 * s * s, e1 * s * s + e2 * c * c, 0.0, (e1 - e2) * c * s};
}

SymTensor Hencky::kirchhoff_stress(const Tensor2& F) const {
  const SymTensor e = log_strain(F);
  const double volumetric = lambda * (e.xx + e.yy);
  return {volumetric + 2.0 * G * e.xx, volumetric + 2.0 * G * e.yy, volumetric, 2.0 * G * e.xy};
}

double Hencky::stored_energy(const Tensor2& F) const {
  const SymTensor e = log_strain(F);
  const double trace = e.xx + e.yy;
  return 0.5 * lambda * trace * trace + G * (e.xx * e.xx + e.yy * e.yy + 2.0 * e.xy * e.xy);
}

IsotropicTangent Hencky::tangent(const Tensor2& F) const {
  const double J = F.det();
  return {lambda / J, G / J};
}

}  // namespace otm
