// Kinematics of the elastic left Cauchy-Green tensor b^e shared by the state-based skeleton
// models (reference §7.1): the trial push-forward b_tr = f b f^T with the incremental
// deformation gradient f (plane strain, f_zz = 1, so b_zz is carried unchanged), and the
// conversions between b and the logarithmic strain eps = 1/2 ln b (coaxial with b).
#pragma once

#include "physics/materials/tensor.hpp"

namespace otm {

// f b f^T for f = [[f.xx, f.xy], [f.yx, f.yy]] in plane and f_zz = 1.
SymTensor push_forward_elastic_b(const Tensor2& f, const SymTensor& b);

// 1/2 ln b (b symmetric positive definite; xz = yz = 0).
SymTensor log_strain_of_b(const SymTensor& b);

// exp(2 eps), the inverse of log_strain_of_b.
SymTensor b_of_log_strain(const SymTensor& eps);

// a : b for plane-strain symmetric tensors (xy counted twice).
inline double double_contraction(const SymTensor& a, const SymTensor& b) {
  return a.xx * b.xx + a.yy * b.yy + a.zz * b.zz + 2.0 * a.xy * b.xy;
}

}  // namespace otm
