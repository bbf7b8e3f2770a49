// Soil skeleton models behind one small interface. Hencky and Drucker-Prager are state-based:
// each material point carries b^e (and c, plastic strain) that the incremental deformation
// gradient of a step advances, so an initial (geostatic) stress can be prescribed. The
// neo-Hookean compaction and Cauchy-Hencky models are total: their stress is a function of F.
#pragma once

#include <type_traits>
#include <variant>

#include "physics/materials/drucker_prager.hpp"
#include "physics/materials/hencky.hpp"
#include "physics/materials/hencky_cauchy.hpp"
#include "physics/materials/neo_hookean_compaction.hpp"

namespace otm {

using Material = std::variant<Hencky, NeoHookeanCompaction, HenckyCauchy, DruckerPrager>;

inline bool is_state_based(const Material& m) {
  return std::holds_alternative<Hencky>(m) || std::holds_alternative<DruckerPrager>(m);
}

// Total models (neo-Hookean compaction, Cauchy-Hencky): Kirchhoff stress of F.
inline SymTensor kirchhoff_stress(const Material& m, const Tensor2& F) {
  if (const auto* nh = std::get_if<NeoHookeanCompaction>(&m)) return nh->kirchhoff_stress(F);
  return std::get<HenckyCauchy>(m).kirchhoff_stress(F);
}

// State-based models: advances the point state by the step's incremental deformation gradient
// f and returns the Kirchhoff stress; `mode` (may be null) receives the return-map branch.
inline SymTensor advance_state(const Material& m, const Tensor2& f, PlasticState& state,
                               ReturnMode* mode) {
  if (const auto* dp = std::get_if<DruckerPrager>(&m)) return dp->update(f, state, mode);
  if (mode) *mode = ReturnMode::elastic;
  return std::get<Hencky>(m).update(f, state);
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
  return std::get<Hencky>(m).elastic_b_for_stress(tau);
}

// Isotropic spatial tangent (per current volume) used by the critical time step estimate; the
// elastic one (K, G) for Drucker-Prager, whose elastoplastic tangent is never stiffer.
inline IsotropicTangent tangent(const Material& m, const Tensor2& F) {
  return std::visit(
      [&](const auto& model) {
        using T = std::decay_t<decltype(model)>;
        if constexpr (std::is_same_v<T, DruckerPrager>) {
          const double J = F.det();
          return IsotropicTangent{(model.K - 2.0 * model.G / 3.0) / J, model.G / J};
        } else {
          return model.tangent(F);
        }
      },
      m);
}

}  // namespace otm
