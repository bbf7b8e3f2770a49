// Finite-strain Drucker-Prager (seed slide "Elasto-plastic"; reference §4.1, §7.1): multiplicative
// split F = F^e F^p, Hencky elasticity (K, G) on the principal logarithmic elastic strains,
// return mapping in principal space with linear hardening / softening H on the cohesion and
// non-associated flow (friction angle phi in the yield function, dilatancy angle psi in the
// plastic potential). Norm form: Phi = ||s|| + 3 alpha_F p - beta c, p = tr(tau)/3 (tension
// positive), s = dev(tau).
#pragma once

#include <array>

#include "physics/materials/tensor.hpp"

namespace otm {

// How the cone is fitted to Mohr-Coulomb (reference §4.1). A soil parameter: the Prandtl limit
// load of the same soil differs by a factor 2.4 between outer cone and plane-strain matching.
enum class ConeMatching { outer, inner, plane_strain };

struct DruckerPragerParameters {
  double bulk_modulus = 0.0;     // K [Pa]
  double shear_modulus = 0.0;    // G [Pa]
  double cohesion = 0.0;         // c0 [Pa]
  double hardening = 0.0;        // H [Pa] per unit equivalent plastic strain (< 0: softening)
  double friction_angle = 0.0;   // phi [rad]
  double dilatancy_angle = 0.0;  // psi [rad]
  ConeMatching cone = ConeMatching::plane_strain;
};

// Which branch of the return map a point took in its last update.
enum class ReturnMode : int { elastic = 0, classical = 1, apex = 2, cutoff = 3 };

// Per-point state: elastic left Cauchy-Green tensor (plane strain, zz kept), current cohesion
// and equivalent plastic strain.
struct PlasticState {
  SymTensor elastic_b{1.0, 1.0, 1.0, 0.0};
  double cohesion = 0.0;
  double plastic_strain = 0.0;
};

// Result of the return map in principal space.
struct PrincipalReturn {
  std::array<double, 3> tau{};             // principal Kirchhoff stresses [Pa]
  std::array<double, 3> elastic_strain{};  // principal elastic log strains after the return
  double delta_gamma = 0.0;   // classical: the multiplier; apex: delta_gamma_2
  double delta_gamma1 = 0.0;  // apex only: ||s_tr|| / (2 G)
  double cohesion = 0.0;      // c_{k+1}
  double delta_plastic_strain = 0.0;
  ReturnMode mode = ReturnMode::elastic;
};

struct DruckerPrager {
  double K = 0.0, G = 0.0;  // [Pa]
  double alpha_F = 0.0;     // friction coefficient of the yield function
  double alpha_Q = 0.0;     // dilatancy coefficient of the plastic potential
  double beta = 0.0;        // cohesion coefficient
  double H = 0.0;           // hardening modulus [Pa]
  double c0 = 0.0;          // initial cohesion [Pa]

  static DruckerPrager from(const DruckerPragerParameters& parameters);

  // Yield function at principal Kirchhoff stresses tau and cohesion c [Pa].
  double yield(const std::array<double, 3>& tau, double c) const;

  // Return map from the trial principal elastic log strains with the cohesion c_k.
  PrincipalReturn return_map(const std::array<double, 3>& trial_strain, double cohesion) const;

  // Consistent tangent d tau_A / d eps^tr_B (principal 3x3, row-major) at the given trial state.
  std::array<double, 9> principal_tangent(const std::array<double, 3>& trial_strain,
                                          double cohesion) const;

  // One step: b^e_tr = f b^e_k f^T with the incremental deformation gradient f (plane strain,
  // f_zz = 1); updates the state and returns the Kirchhoff stress. Objective under rotations.
  SymTensor update(const Tensor2& f, PlasticState& state, ReturnMode* mode = nullptr) const;

  // Elastic state b^e consistent with a given Kirchhoff stress (inverse Hencky), for the
  // geostatic initial state (reference §5).
  SymTensor elastic_b_for_stress(const SymTensor& tau) const;

  // Kirchhoff stress of an elastic state (Hencky on the principal log strains of b^e).
  SymTensor stress_of(const SymTensor& elastic_b) const;
  // Elastic stored energy per reference volume [J/m^3] of b^e.
  double stored_energy_of(const SymTensor& elastic_b) const;
};

}  // namespace otm
