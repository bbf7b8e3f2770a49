#include "physics/materials/neo_hookean_compaction.hpp"

#include <cmath>
#include <limits>

namespace otm {

double NeoHookeanCompaction::volumetric_stress(double J) const {
  return lambda * porosity0 * J * (J - 1.0) / (J - 1.0 + porosity0);
}

// J f' = lambda n0 J [J^2 + (1 - n0)(1 - 2J)] / (J - 1 + n0)^2 (reference §7.2).
double NeoHookeanCompaction::volumetric_stiffness(double J) const {
  const double gap = J - 1.0 + porosity0;
  return lambda * porosity0 * J * (J * J + (1.0 - porosity0) * (1.0 - 2.0 * J)) / (gap * gap);
}

SymTensor NeoHookeanCompaction::kirchhoff_stress(const Tensor2& F) const {
  const double J = F.det();
  if (J <= 1.0 - porosity0) {
    const double inf = -std::numeric_limits<double>::infinity();
    return {inf, inf, inf, 0.0};  // beyond the compaction point: caught by the stability guard
  }
  const SymTensor b = left_cauchy_green(F);
  const double f = volumetric_stress(J);
  return {G * (b.xx - 1.0) + f, G * (b.yy - 1.0) + f, f, G * b.xy};
}

// W = G/2 (tr b - 3) - G ln J + lambda n0 [(J - 1) - n0 ln((J - 1 + n0) / n0)], so that
// tau = 2 (dW/db) b reproduces the stress above.
double NeoHookeanCompaction::stored_energy(const Tensor2& F) const {
  const double J = F.det();
  const SymTensor b = left_cauchy_green(F);
  const double n0 = porosity0;
  return 0.5 * G * (b.xx + b.yy + b.zz - 3.0) - G * std::log(J) +
         lambda * n0 * ((J - 1.0) - n0 * std::log((J - 1.0 + n0) / n0));
}

// Spatial tangent c = 2 (G - f) II + J f' I (x) I (reference §7.2), per current volume.
IsotropicTangent NeoHookeanCompaction::tangent(const Tensor2& F) const {
  const double J = F.det();
  return {volumetric_stiffness(J) / J, (G - volumetric_stress(J)) / J};
}

}  // namespace otm
