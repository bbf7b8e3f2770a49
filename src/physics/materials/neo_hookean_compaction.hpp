// Neo-Hookean with compaction point (Ehlers & Eipper 2001; seed slide "Hyperelastic"):
//   tau = G (b - I) + f(J) I,  f(J) = lambda n0 J (J - 1) / (J - 1 + n0),
// singular at the compaction point J = 1 - n0 (all pores closed), n0 the initial porosity.
#pragma once

#include "physics/materials/tensor.hpp"

namespace otm {

struct NeoHookeanCompaction {
  double lambda = 0.0;     // Lame's first parameter [Pa]
  double G = 0.0;          // shear modulus [Pa]
  double porosity0 = 0.0;  // initial porosity n0 [-]

  double volumetric_stress(double J) const;     // f(J)
  double volumetric_stiffness(double J) const;  // J f'(J)
  SymTensor kirchhoff_stress(const Tensor2& F) const;
  double stored_energy(const Tensor2& F) const;
  IsotropicTangent tangent(const Tensor2& F) const;
};

}  // namespace otm
