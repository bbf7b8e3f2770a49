#include "physics/materials/hencky_cauchy.hpp"

#include <algorithm>
#include <cmath>

#include "physics/materials/hencky.hpp"

namespace otm {

namespace {

// g(v) = integral_0^1 s e^{s v} ds = ((v - 1) e^v + 1) / v^2 = sum_k v^k / (k! (k + 2)).
double proportional_path_factor(double v) {
  if (std::abs(v) < 1e-3) return 0.5 + v / 3.0 + v * v / 8.0 + v * v * v / 30.0;
  return ((v - 1.0) * std::exp(v) + 1.0) / (v * v);
}

}  // namespace

SymTensor HenckyCauchy::cauchy_stress(const Tensor2& F) const {
  // The same linear map of the log strain as Hencky's Kirchhoff stress, read as Cauchy stress.
  return Hencky{lambda, G}.kirchhoff_stress(F);
}

SymTensor HenckyCauchy::kirchhoff_stress(const Tensor2& F) const {
  const SymTensor s = cauchy_stress(F);
  const double J = F.det();
  return {J * s.xx, J * s.yy, J * s.zz, J * s.xy};
}

// W = integral_0^1 tau(s eps) : eps ds with tau = e^{s tr eps} s (lambda tr eps I + 2 G eps), so
// W = g(tr eps) (lambda (tr eps)^2 + 2 G eps : eps).
double HenckyCauchy::stored_energy(const Tensor2& F) const {
  const SymTensor e = log_strain(F);
  const double trace = e.xx + e.yy;
  const double quadratic =
      lambda * trace * trace + 2.0 * G * (e.xx * e.xx + e.yy * e.yy + 2.0 * e.xy * e.xy);
  return proportional_path_factor(trace) * quadratic;
}

// d tau = J (lambda tr(d eps) I + 2 G d eps) + tau tr(d eps): per current volume lambda, G plus
// sigma' (x) I, bounded above by its largest principal value where that is tensile (in
// compression the term lowers the stiffness, so dropping it keeps dt on the safe side).
IsotropicTangent HenckyCauchy::tangent(const Tensor2& F) const {
  const SymTensor s = cauchy_stress(F);
  const PrincipalPlane in_plane = principal_plane(s);
  const double largest = std::max({in_plane.value1, s.zz, 0.0});
  return {lambda + largest, G};
}

}  // namespace otm
