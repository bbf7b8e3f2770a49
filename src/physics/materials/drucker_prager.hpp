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
  double bulk_modulus = 0.0;       // K [Pa]
  double shear_modulus = 0.0;      // G [Pa]
  double cohesion = 0.0;           // c0 [Pa]
  double hardening = 0.0;          // H [Pa] per unit equivalent plastic strain (< 0: softening)
  double residual_cohesion = 0.0;  // c_r [Pa]: softening stops there, c = max(c0 + H eps_p, c_r)
  double friction_angle = 0.0;     // phi [rad]
  double dilatancy_angle = 0.0;    // psi [rad]
  ConeMatching cone = ConeMatching::plane_strain;
};

// Which branch of the return map a point took in its last update.
//  - elastic:   Phi_tr <= 0.
//  - classical: Phi_tr > 0 and p_tr <= p_lim (§7.1 step 5, closed form).
//  - apex:      p_tr > p_lim and alpha_Q > 0 (§7.1 step 6, Newton on dgamma_2).
//  - cutoff:    p_tr > p_lim and alpha_Q <= 0 (psi <= 0), where no apex return exists: the
//               classical return would flip the deviator (2 G dgamma > ||s_tr||) and the flow
//               rule can no longer bring p to the apex. Policy: s = 0 and p = beta c_{k+1} /
//               (3 alpha_F) (the apex of the updated cone, so Phi = 0 exactly); the plastic
//               strain increment is whatever takes eps^tr to that state, deviatoric part
//               e^tr (= dgamma1 n) and volumetric part (p_tr - p)/K, and the cohesion is
//               hardened by its norm like the apex branch, c_{k+1} = c_k + H R with
//               R = sqrt(dgamma1^2 + ((p_tr - p)/K)^2 / 3) >= 0 (solved by Newton on p).
//               Why: it is the apex return with the volumetric flow left free (for alpha_Q > 0
//               it gives exactly the apex result), it ends on the yield surface, and it is
//               continuous with the classical return at p_tr = p_lim (there R = sqrt(1 + 3
//               alpha_Q^2) dgamma1 and p = apex). The alternative p = min(p_tr, apex) would
//               end strictly inside the cone and jump by up to (apex - p_lim) at p_lim.
enum class ReturnMode : int { elastic = 0, classical = 1, apex = 2, cutoff = 3 };

// Per-point state: elastic left Cauchy-Green tensor (plane strain, zz kept), current cohesion
// and equivalent plastic strain. Start from DruckerPrager::initial_state() (cohesion = c0), or
// set elastic_b from elastic_b_for_stress for a prestressed point. The state-based path of the
// implicit scheme (state_return.hpp) carries Modified Cam-Clay's p'_c in preconsolidation (0
// for the other models, which leave it alone) and its plastic shear strain in plastic_strain.
struct PlasticState {
  SymTensor elastic_b{1.0, 1.0, 1.0, 0.0};
  double cohesion = 0.0;
  double plastic_strain = 0.0;
  double preconsolidation = 0.0;  // p'_c [Pa] of Modified Cam-Clay
};

// Result of the return map in principal space.
struct PrincipalReturn {
  std::array<double, 3> tau{};             // principal Kirchhoff stresses [Pa]
  std::array<double, 3> elastic_strain{};  // principal elastic log strains after the return
  double delta_gamma = 0.0;           // classical: the multiplier; apex: delta_gamma_2; cutoff: 0
  double delta_gamma1 = 0.0;          // apex and cutoff: ||s_tr|| / (2 G)
  double cohesion = 0.0;              // c_{k+1}
  double delta_plastic_strain = 0.0;  // ||delta eps^p|| (Frobenius, principal components)
  ReturnMode mode = ReturnMode::elastic;
};

struct DruckerPrager {
  double K = 0.0, G = 0.0;  // [Pa]
  double alpha_F = 0.0;     // friction coefficient of the yield function
  double alpha_Q = 0.0;     // dilatancy coefficient of the plastic potential
  double beta = 0.0;        // cohesion coefficient
  double H = 0.0;           // hardening modulus [Pa]
  double c0 = 0.0;          // initial cohesion [Pa]
  double c_residual = 0.0;  // residual cohesion [Pa], the floor of softening (0 <= c_r <= c0)

  // alpha_F, alpha_Q, beta from the cone matching table of §4.1 (angles in radians).
  // phi = 0 is allowed (alpha_F = 0: the apex is at infinity, every plastic step is classical).
  // Assumes |H| beta / (3 alpha_F) well below K (true for soils by orders of magnitude), which
  // keeps the scalar Newton equations of the apex and cut-off branches monotone. Softening
  // (H < 0) stops at the residual cohesion: c = max(c0 + H eps_p, c_r), reached at
  // eps_p = (c0 - c_r) / |H|. The return map is backward Euler, so the cohesion enters only at
  // the end of the step: a step that ends on the floor is the return with H = 0 and c = c_r.
  static DruckerPrager from(const DruckerPragerParameters& parameters);

  PlasticState initial_state() const { return {SymTensor{1.0, 1.0, 1.0, 0.0}, c0, 0.0}; }

  // Yield function at principal Kirchhoff stresses tau and cohesion c [Pa].
  double yield(const std::array<double, 3>& tau, double c) const;

  // Apex pressure beta c / (3 alpha_F) of the cone with cohesion c (+inf if alpha_F = 0).
  double apex_pressure(double c) const;
  // p_lim of §7.1 step 4 for a trial deviator norm ||s_tr|| and cohesion c_k: the trial
  // pressure above which the classical return would reverse the deviator (+inf if alpha_F = 0).
  double apex_limit_pressure(double trial_deviator_norm, double c) const;

  // Return map from the trial principal elastic log strains (any order) with the cohesion c_k
  // (>= c_r).
  PrincipalReturn return_map(const std::array<double, 3>& trial_strain, double cohesion) const;

  // Consistent tangent d tau_A / d eps^tr_B (principal 3x3, row-major) at the given trial state.
  std::array<double, 9> principal_tangent(const std::array<double, 3>& trial_strain,
                                          double cohesion) const;
  // Both at once (one return map); tangent may be null.
  PrincipalReturn return_map_with_tangent(const std::array<double, 3>& trial_strain,
                                          double cohesion, std::array<double, 9>* tangent) const;

  // One step: b^e_tr = f b^e_k f^T with the incremental deformation gradient f (plane strain,
  // f_zz = 1, so b^e_zz enters the trial unchanged); closed-form 2x2 spectral decomposition,
  // return map, b^e_{k+1} = sum exp(2 eps^e_A) n_A (x) n_A. Updates the state (b^e, cohesion,
  // plastic_strain += delta) and returns the Kirchhoff stress tau = sum tau_A n_A (x) n_A.
  // Objective under rotations. Requires det f > 0.
  SymTensor update(const Tensor2& f, PlasticState& state, ReturnMode* mode = nullptr) const;

  // Elastic state b^e consistent with a given Kirchhoff stress (inverse Hencky), for the
  // geostatic initial state (reference §5).
  SymTensor elastic_b_for_stress(const SymTensor& tau) const;

  // The return map with linear hardening H throughout (no residual floor).
  PrincipalReturn linear_return(const std::array<double, 3>& trial_strain, double cohesion,
                                std::array<double, 9>* tangent) const;

  // Kirchhoff stress of an elastic state (Hencky on the principal log strains of b^e).
  SymTensor stress_of(const SymTensor& elastic_b) const;
  // Elastic stored energy per reference volume [J/m^3] of b^e: 1/2 K eps_v^2 + G ||e||^2 on the
  // principal log strains.
  double stored_energy_of(const SymTensor& elastic_b) const;
};

}  // namespace otm
