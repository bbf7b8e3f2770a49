// Small plane-strain tensors: the in-plane 2x2 deformation gradient (F_zz = 1) and the
// symmetric 3x3 stress with its out-of-plane component.
#pragma once

namespace otm {

struct Tensor2 {
  double xx = 1.0, xy = 0.0, yx = 0.0, yy = 1.0;
  double det() const { return xx * yy - xy * yx; }
};

struct SymTensor {  // xz = yz = 0 in plane strain
  double xx = 0.0, yy = 0.0, zz = 0.0, xy = 0.0;
};

// Isotropic spatial tangent c = lambda I (x) I + 2 mu II (per current volume).
struct IsotropicTangent {
  double lambda = 0.0, mu = 0.0;
};

// Left Cauchy-Green tensor b = F F^T, in-plane part (b_zz = 1).
inline SymTensor left_cauchy_green(const Tensor2& F) {
  return {F.xx * F.xx + F.xy * F.xy, F.yx * F.yx + F.yy * F.yy, 1.0, F.xx * F.yx + F.xy * F.yy};
}

// Principal values and the angle of the first principal direction of the in-plane part.
struct PrincipalPlane {
  double value1, value2;  // value1 >= value2
  double cos, sin;        // first principal direction (cos, sin)
};
PrincipalPlane principal_plane(const SymTensor& s);

}  // namespace otm
