// Kinematics of the elastic left Cauchy-Green tensor b^e shared by the state-based skeleton
// models (reference §7.1): the trial push-forward b_tr = f b f^T with the incremental
// deformation gradient f (plane strain, f_zz = 1, so b_zz is carried unchanged), and the
// conversions between b and the logarithmic strain eps = 1/2 ln b (coaxial with b).
#pragma once

#include <array>
#include <cmath>

#include "physics/materials/tensor.hpp"

namespace otm {

// f b f^T for f = [[f.xx, f.xy], [f.yx, f.yy]] in plane and f_zz = 1.
SymTensor push_forward_elastic_b(const Tensor2& f, const SymTensor& b);

// 1/2 ln b (b symmetric positive definite; xz = yz = 0).
SymTensor log_strain_of_b(const SymTensor& b);

// exp(2 eps), the inverse of log_strain_of_b.
SymTensor b_of_log_strain(const SymTensor& eps);

// Closed-form spectral decomposition of the in-plane block: the same values as principal_plane
// (tensor.hpp), but the first eigenprojection n1 (x) n1 = [[cc, cs], [cs, ss]] comes from
// cos 2theta = d / r and sin 2theta = xy / r without atan2, cos and sin (those took about half of
// the state-based update's time). Equal eigenvalues (r = 0) take the x axis; every frame is then
// exact, since an isotropic return map keeps equal principal values equal.
struct InPlaneSpectrum {
  double value1, value2;  // value1 >= value2
  double cc, ss, cs;      // n1 (x) n1; n2 (x) n2 = I - n1 (x) n1
};
inline InPlaneSpectrum spectrum_of(const SymTensor& t) {
  const double mean = 0.5 * (t.xx + t.yy), half_difference = 0.5 * (t.xx - t.yy);
  const double radius = std::sqrt(half_difference * half_difference + t.xy * t.xy);
  if (!(radius > 0.0)) return {mean, mean, 1.0, 0.0, 0.0};
  const double cos2 = half_difference / radius, sin2 = t.xy / radius;
  return {mean + radius, mean - radius, 0.5 * (1.0 + cos2), 0.5 * (1.0 - cos2), 0.5 * sin2};
}

// value1 n1 (x) n1 + value2 n2 (x) n2 in-plane, value3 out of plane.
inline SymTensor compose(double value1, double value2, double value3,
                         const InPlaneSpectrum& frame) {
  return {value1 * frame.cc + value2 * frame.ss, value1 * frame.ss + value2 * frame.cc, value3,
          (value1 - value2) * frame.cs};
}

// Principal log strains 1/2 ln b of b^e (the in-plane pair in the order of spectrum_of, then
// zz) and the frame of the pair.
struct PrincipalStrain {
  std::array<double, 3> strain;
  InPlaneSpectrum frame;
};
inline PrincipalStrain principal_strain_of(const SymTensor& elastic_b) {
  const InPlaneSpectrum principal = spectrum_of(elastic_b);
  return {{0.5 * std::log(principal.value1), 0.5 * std::log(principal.value2),
           0.5 * std::log(elastic_b.zz)},
          principal};
}

// a : b for plane-strain symmetric tensors (xy counted twice).
inline double double_contraction(const SymTensor& a, const SymTensor& b) {
  return a.xx * b.xx + a.yy * b.yy + a.zz * b.zz + 2.0 * a.xy * b.xy;
}

}  // namespace otm
