// Soil skeleton models behind one small interface: a material is a value type that maps the
// deformation gradient (plane strain, F_zz = 1) to the effective Kirchhoff stress.
// The Drucker-Prager model joins the variant later with its per-point state.
#pragma once

#include <variant>

#include "physics/materials/hencky.hpp"
#include "physics/materials/hencky_cauchy.hpp"
#include "physics/materials/neo_hookean_compaction.hpp"

namespace otm {

using Material = std::variant<Hencky, NeoHookeanCompaction, HenckyCauchy>;

inline SymTensor kirchhoff_stress(const Material& m, const Tensor2& F) {
  return std::visit([&](const auto& model) { return model.kirchhoff_stress(F); }, m);
}

// Stored energy per unit reference volume [J/m^3].
inline double stored_energy(const Material& m, const Tensor2& F) {
  return std::visit([&](const auto& model) { return model.stored_energy(F); }, m);
}

// Isotropic spatial tangent (per current volume) used by the critical time step estimate.
inline IsotropicTangent tangent(const Material& m, const Tensor2& F) {
  return std::visit([&](const auto& model) { return model.tangent(F); }, m);
}

}  // namespace otm
