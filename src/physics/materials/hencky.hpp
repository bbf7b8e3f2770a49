// Hencky elasticity: Kirchhoff stress linear in the logarithmic strain,
// tau = lambda tr(eps) I + 2 G eps with eps = 1/2 ln b. Objective, and reduces to linear
// elasticity at small strain (for checks against linear theory).
#pragma once

#include "physics/materials/tensor.hpp"

namespace otm {

struct Hencky {
  double lambda = 0.0;  // Lame's first parameter [Pa]
  double G = 0.0;       // shear modulus [Pa]

  SymTensor kirchhoff_stress(const Tensor2& F) const;
  double stored_energy(const Tensor2& F) const;
  IsotropicTangent tangent(const Tensor2& F) const;
};

// Logarithmic strain 1/2 ln(F F^T), plane strain (eps_zz = 0).
SymTensor log_strain(const Tensor2& F);

}  // namespace otm
