// Finite-strain Modified Cam-Clay (reference §7.3, after Borja & Tamagnini): multiplicative split
// F = F^e F^p, b^e advanced by the incremental deformation gradient like Drucker-Prager (§7.1),
// and a return map in principal logarithmic elastic strains with associated flow.
//
// A member of the Material variant (material.hpp), started from a uniform
// initial.effective_stress or the geostatic stage (app/geostatic.cpp): the explicit scheme
// advances it through update() (material.hpp advance_state), the implicit scheme through
// return_map_with_tangent in state_return.hpp, whose principal tangent becomes the spatial one
// there.
//
// Signs: tau is tension positive (§0). The model works with p' = -tr(tau)/3 (compression
// positive), q = sqrt(3/2) ||dev tau||, eps_v = eps_1 + eps_2 + eps_3 (ln J, negative in
// compression) and eps_s = sqrt(2/3) ||dev eps||.
//
// - Elasticity (hyperelastic, with a stored energy): p' = p'_ref exp(-eps_v^e / kappa*) and a
//   constant shear modulus G, q = 3 G eps_s^e. Stored energy per reference volume
//   psi = kappa* p' + G ||dev eps^e||^2, which vanishes as p' -> 0 without shear.
//   Why constant G rather than Borja-Tamagnini's alpha coupling: with alpha != 0 the pressure
//   depends on eps_s^e as well, the return map becomes a three-unknown system, and none of the
//   closed forms of §7.3 hold (they need a volumetric law independent of eps_s^e). A constant
//   Poisson ratio (G proportional to p') has no stored energy and is not offered.
// - Yield f = q^2/M^2 + p'(p' - p'_c); hardening p'_c = p'_c,n exp(-d eps_v^p / (lambda* -
//   kappa*)), backward Euler over the step; associated flow d eps^p = d gamma df/dtau.
// - Return map: at fixed principal directions the deviator only scales, dev eps^e =
//   dev eps^tr / D with D = 1 + 6 G d gamma / M^2 = e^u. With x = d eps_v^p the step solves
//     r_flow  = x + d gamma (2 p' - p'_c) = 0                 (volumetric flow rule),
//     r_yield = ln(q^2/M^2 + p'^2) - ln p' - ln p'_c = 0        (f = 0 in logarithmic form),
//   with p' = p'_tr e^{x/kappa*}, p'_c = p'_c,n e^{-x/(lambda*-kappa*)}, q = q_tr e^{-u}.
//   Newton on (x, u) from the trial fails for large steps (its Jacobian changes sign there), so
//   u is eliminated instead: on the ellipse of a given x, q = M sqrt(p'(p'_c - p')) fixes
//   d gamma, and r_flow(x) is one scalar equation with a known bracket (between 0 and the x of
//   2 p' = p'_c inside the cap, between that x and the cap beyond it), solved to 1e-3 by Newton
//   in ln(x_cap - x) with bisection as the safeguard; Newton on both residuals in (x, u) then
//   finishes (the ellipse form loses digits near the cap, where p'_c - p' cancels). An
//   isotropic trial ends on the cap in closed form. The final (x, u) must satisfy both
//   residuals, |r_flow| <= tol (|x| + d gamma (2 p' + p'_c)) and
//   |r_yield| <= tol; otherwise the result says converged = false and update() leaves the state
//   alone. Nothing is capped silently: the caller decides (the explicit run stops naming the
//   point; the implicit scheme fails the Newton step and halves dt). The tangent differentiates
//   the two residuals at the solution.
// - p' -> 0: the elastic law keeps p' > 0 for every finite strain (|eps_v^e| < 700 kappa*,
//   beyond which exp under- or overflows; J = e^{+-14} for kappa* = 0.02), so a dilating point
//   approaches the stress-free state asymptotically. Dilation on the dry side softens p'_c;
//   p'_c never drops below minimum_preconsolidation (> 0): a step whose hardened p'_c would
//   end below it is solved again with p'_c held at the floor (perfect plasticity on the
//   smallest ellipse, flagged by on_floor). Every finite trial state therefore returns to a
//   finite stress with p' > 0; no NaN.
#pragma once

#include <array>

#include "physics/materials/tensor.hpp"

namespace otm {

// Per-point state of the model; preconsolidation carries p'_c (it is not a cohesion).
struct CamClayState {
  SymTensor elastic_b{1.0, 1.0, 1.0, 0.0};  // b^e (plane strain, zz kept)
  double preconsolidation = 0.0;            // p'_c [Pa], compression positive
  double plastic_volumetric_strain = 0.0;   // sum of d eps_v^p (negative: compaction)
  double plastic_shear_strain = 0.0;        // sum of d eps_s^p >= 0
};

enum class CamClayBranch : int { elastic = 0, plastic = 1 };

struct CamClayReturn {
  std::array<double, 3> tau{};             // principal Kirchhoff stresses [Pa]
  std::array<double, 3> elastic_strain{};  // principal elastic log strains after the return
  double preconsolidation = 0.0;           // p'_c at the end of the step
  double delta_gamma = 0.0;                // plastic multiplier [1/Pa]
  double delta_volumetric = 0.0;           // d eps_v^p (compression negative)
  double delta_shear = 0.0;                // d eps_s^p = 2 d gamma q / M^2 >= 0
  int iterations = 0;                      // Newton updates taken (0 when elastic)
  bool converged = true;
  bool on_floor = false;  // p'_c held at minimum_preconsolidation in this step
  CamClayBranch branch = CamClayBranch::elastic;
};

// The result of update(): the Kirchhoff stress and the principal return it came from.
struct CamClayStep {
  SymTensor tau;
  CamClayReturn principal;
};

struct ModifiedCamClay {
  double lambda_star = 0.0;               // slope of the NCL in (ln p', ln J)
  double kappa_star = 0.0;                // slope of a swelling line, 0 < kappa* < lambda*
  double critical_state_ratio = 0.0;      // M
  double shear_modulus = 0.0;             // G [Pa], constant
  double reference_pressure = 0.0;        // p'_ref [Pa]: p' at eps_v^e = 0
  double minimum_preconsolidation = 0.0;  // floor of p'_c [Pa], > 0
  int max_iterations = 50;                // Newton updates before reporting non-convergence
  double tolerance = 1e-12;               // relative residual of the Newton test

  // p' and q of principal Kirchhoff stresses.
  static double mean_pressure(const std::array<double, 3>& tau);
  static double deviatoric_stress(const std::array<double, 3>& tau);
  // p'_c of the yield ellipse through (p', q), p' > 0: p' + q^2 / (M^2 p').
  static double ellipse_through(double mean_pressure, double q, double critical_state_ratio);
  // The default K0 of the geostatic stage, Jaky's 1 - sin(phi_cs), with the critical-state
  // friction angle of triaxial compression: sin(phi_cs) = 3 M / (6 + M).
  static double default_K0(double critical_state_ratio);
  // f(p', q; p'_c) of principal Kirchhoff stresses.
  double yield(const std::array<double, 3>& tau, double preconsolidation) const;

  // State of an isotropic start b^e = elastic_b_for_stress(-p'_0 I) with p'_c = p'_c0.
  CamClayState initial_state(double mean_pressure, double preconsolidation) const;

  // Return map from the trial principal elastic log strains (any order) with the committed
  // p'_c (raised to the floor if below it).
  CamClayReturn return_map(const std::array<double, 3>& trial_strain,
                           double preconsolidation) const;
  // The same, and d tau_A / d eps^tr_B (3x3, row-major) into tangent unless it is null. After a
  // non-converged return the tangent is that of the last iterate.
  CamClayReturn return_map_with_tangent(const std::array<double, 3>& trial_strain,
                                        double preconsolidation,
                                        std::array<double, 9>* tangent) const;

  // One step with the incremental deformation gradient f (plane strain, f_zz = 1, det f > 0):
  // trial b^e_tr = f b^e f^T, return map on its principal log strains, b^e_{k+1} from the
  // returned elastic strains. Objective. If the return does not converge, state is left
  // unchanged and the result carries converged = false with the last iterate's stress.
  [[nodiscard]] CamClayStep update(const Tensor2& f, CamClayState& state) const;

  // Kirchhoff stress and stored energy per reference volume [J/m^3] of an elastic state.
  SymTensor stress_of(const SymTensor& elastic_b) const;
  double stored_energy_of(const SymTensor& elastic_b) const;

  // b^e of a Kirchhoff stress (inverse of stress_of). Defined for compressive mean stress only:
  // for p' = -tr(tau)/3 below minimum_preconsolidation (tension, zero or tiny compression) the
  // volumetric part is taken at p' = minimum_preconsolidation and the deviator kept, so b^e is
  // finite but stress_of(b^e) != tau. A scene reader must reject such a start as bad input.
  SymTensor elastic_b_for_stress(const SymTensor& tau) const;
};

}  // namespace otm
