// Soil skeleton models behind one small interface. Hencky, Drucker-Prager and Modified Cam-Clay
// are state-based: each material point carries b^e (and c or p'_c, plastic strain) that the
// incremental deformation gradient of a step advances, so an initial (geostatic) stress can be
// prescribed. The neo-Hookean compaction and Cauchy-Hencky models are total: their stress is a
// function of F.
#pragma once

#include <array>
#include <stdexcept>
#include <type_traits>
#include <variant>

#include "physics/materials/drucker_prager.hpp"
#include "physics/materials/elastic_state.hpp"
#include "physics/materials/hencky.hpp"
#include "physics/materials/hencky_cauchy.hpp"
#include "physics/materials/modified_cam_clay.hpp"
#include "physics/materials/neo_hookean_compaction.hpp"

namespace otm {

using Material =
    std::variant<Hencky, NeoHookeanCompaction, HenckyCauchy, DruckerPrager, ModifiedCamClay>;

inline bool is_state_based(const Material& m) {
  return std::holds_alternative<Hencky>(m) || std::holds_alternative<DruckerPrager>(m) ||
         std::holds_alternative<ModifiedCamClay>(m);
}

// Total models (neo-Hookean compaction, Cauchy-Hencky): Kirchhoff stress of F.
inline SymTensor kirchhoff_stress(const Material& m, const Tensor2& F) {
  if (const auto* nh = std::get_if<NeoHookeanCompaction>(&m)) return nh->kirchhoff_stress(F);
  return std::get<HenckyCauchy>(m).kirchhoff_stress(F);
}

// The step of a state-based model: the Kirchhoff stress, and whether its return map converged
// (false only for a Modified Cam-Clay point, whose state is then left as it was and whose
// stress is that of the last iterate).
struct StateStep {
  SymTensor tau;
  bool converged = true;
};

// State-based models: advances the point state by the step's incremental deformation gradient
// f; `preconsolidation` is Cam-Clay's p'_c, read and advanced (the other models leave it
// alone); `mode` (may be null) receives the return-map branch (Cam-Clay: elastic, or classical
// for a plastic step). Cam-Clay's state.plastic_strain accumulates its plastic shear strain.
inline StateStep advance_state(const Material& m, const Tensor2& f, PlasticState& state,
                               double& preconsolidation, ReturnMode* mode) {
  if (const auto* dp = std::get_if<DruckerPrager>(&m)) return {dp->update(f, state, mode)};
  if (const auto* mcc = std::get_if<ModifiedCamClay>(&m)) {
    CamClayState clay{state.elastic_b, preconsolidation, 0.0, state.plastic_strain};
    const CamClayStep step = mcc->update(f, clay);
    state.elastic_b = clay.elastic_b;
    state.plastic_strain = clay.plastic_shear_strain;
    preconsolidation = clay.preconsolidation;
    if (mode)
      *mode = step.principal.branch == CamClayBranch::plastic ? ReturnMode::classical
                                                              : ReturnMode::elastic;
    return {step.tau, step.principal.converged};
  }
  if (mode) *mode = ReturnMode::elastic;
  return {std::get<Hencky>(m).update(f, state)};
}

// The same for the models whose return always converges (Hencky, Drucker-Prager). Modified
// Cam-Clay takes the overload above or state_return.hpp, which report its convergence flag.
inline SymTensor advance_state(const Material& m, const Tensor2& f, PlasticState& state,
                               ReturnMode* mode) {
  if (std::holds_alternative<ModifiedCamClay>(m))
    throw std::logic_error("advance_state: Modified Cam-Clay needs its p'_c");
  double unused = 0.0;
  return advance_state(m, f, state, unused, mode).tau;
}

// State-based models in principal space: the return from the trial principal elastic log
// strains (any order) with the committed cohesion, and d tau_A / d eps^tr_B (3x3, row-major)
// if tangent is not null. The implicit scheme's residual and tangent reach every state-based
// model through this alone (physics/materials/state_return.hpp): a new isotropic model needs
// its return map and this principal tangent, nothing in spatial form.
// Modified Cam-Clay, whose return reads and advances p'_c and can fail to converge, is reached
// through its own return_map_with_tangent in state_return.cpp, not through this function.
inline PrincipalReturn principal_return(const Material& m,
                                        const std::array<double, 3>& trial_strain, double cohesion,
                                        std::array<double, 9>* tangent) {
  if (const auto* dp = std::get_if<DruckerPrager>(&m))
    return dp->return_map_with_tangent(trial_strain, cohesion, tangent);
  if (std::holds_alternative<ModifiedCamClay>(m))
    throw std::logic_error("principal_return: Modified Cam-Clay needs its p'_c (state_return)");
  return std::get<Hencky>(m).principal_return(trial_strain, cohesion, tangent);
}

// Elastic stored energy per unit reference volume [J/m^3]: of F for the total model, of the
// point's b^e for the state-based ones.
inline double stored_energy(const Material& m, const Tensor2& F, const SymTensor& elastic_b) {
  return std::visit(
      [&](const auto& model) {
        using T = std::decay_t<decltype(model)>;
        if constexpr (std::is_same_v<T, NeoHookeanCompaction> || std::is_same_v<T, HenckyCauchy>) {
          return model.stored_energy(F);
        } else {
          return model.stored_energy_of(elastic_b);
        }
      },
      m);
}

// Elastic state b^e of a prescribed Kirchhoff stress (state-based models only).
inline SymTensor elastic_b_for_stress(const Material& m, const SymTensor& tau) {
  if (const auto* dp = std::get_if<DruckerPrager>(&m)) return dp->elastic_b_for_stress(tau);
  if (const auto* mcc = std::get_if<ModifiedCamClay>(&m)) return mcc->elastic_b_for_stress(tau);
  return std::get<Hencky>(m).elastic_b_for_stress(tau);
}

// Elastic trial Kirchhoff stress after a further incremental deformation gradient f, the point's
// state left unchanged: of f F for the total models, of f b^e f^T (no return map) for the
// state-based ones. The critical time step linearises it: the elastoplastic response is never
// stiffer than the elastic trial.
inline SymTensor trial_kirchhoff_stress(const Material& m, const Tensor2& f, const Tensor2& F,
                                        const SymTensor& elastic_b) {
  if (!is_state_based(m)) {
    return kirchhoff_stress(m, Tensor2{f.xx * F.xx + f.xy * F.yx, f.xx * F.xy + f.xy * F.yy,
                                       f.yx * F.xx + f.yy * F.yx, f.yx * F.xy + f.yy * F.yy});
  }
  const SymTensor b = push_forward_elastic_b(f, elastic_b);
  if (const auto* dp = std::get_if<DruckerPrager>(&m)) return dp->stress_of(b);
  if (const auto* mcc = std::get_if<ModifiedCamClay>(&m)) return mcc->stress_of(b);
  return std::get<Hencky>(m).stress_of(b);
}

}  // namespace otm
