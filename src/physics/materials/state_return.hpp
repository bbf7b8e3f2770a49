// The step of a state-based isotropic skeleton model (Hencky, Drucker-Prager, Modified Cam-Clay;
// reference §7.1, §7.3) from a point's committed state, written once for every such model: the
// trial b^e_tr = dF b^e_n dF^T, its principal log strains, the model's return map in principal
// space (material.hpp principal_return; Cam-Clay's own, with its p'_c and convergence flag)
// and, on request, the spatial tangent d tau / d b^e_tr (stress_derivative.hpp). The committed
// state is only read: the implicit scheme's residual evaluates this at every iterate, and after
// Newton converges the state advances to exactly the result of the converged iterate
// (docs/implicit.md "Consistent tangent", "The plastic history").
#pragma once

#include "physics/materials/stress_derivative.hpp"

namespace otm {

struct StateReturn {
  SymTensor tau;             // Kirchhoff stress [Pa]
  SymTensor trial_b;         // b^e_tr (plane strain, zz kept)
  PlasticState state;        // after the step: b^e_{n+1}, c_{n+1} or p'_c, plastic strain
  double dissipation = 0.0;  // tau : delta eps^p of the step per reference volume [J/m^3]
  ReturnMode mode = ReturnMode::elastic;  // Cam-Clay: elastic, or classical for a plastic step
  // False only for a Modified Cam-Clay return map that did not converge: tau and the tangent
  // are then those of its last iterate and state is the committed one (with the committed
  // b^e_n only if state_return had it), never to be committed. The implicit scheme fails the
  // Newton step on it (schemes/implicit/newton.hpp), which halves dt.
  bool converged = true;
};

// The step with the incremental deformation gradient dF (det dF > 0) from committed (b^e_n,
// c_n, plastic strain, p'_c); tangent (may be null) receives d tau / d b^e_tr.
StateReturn state_return(const Material& m, const Tensor2& dF, const PlasticState& committed,
                         SpatialTangent* tangent = nullptr);

// The same from the trial b^e_tr itself (committed.elastic_b is not read).
StateReturn state_return_of_trial(const Material& m, const SymTensor& trial_b,
                                  const PlasticState& committed, SpatialTangent* tangent = nullptr);

}  // namespace otm
