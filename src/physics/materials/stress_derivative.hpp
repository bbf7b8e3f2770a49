// The material part of the implicit scheme's consistent tangent: the directional derivative of
// the Kirchhoff stress of the elastic models with respect to their left Cauchy-Green tensor,
// dtau = (d tau / d b)[db], for an in-plane db (db.zz = 0: plane strain, F_zz = 1).
//   Hencky (state-based): tau = lambda tr(eps) I + 2 G eps, eps = ln(b^e) / 2 (b_zz kept), so
//     dtau = lambda tr(d eps) I + 2 G d eps with d eps = d ln(b)[db] / 2 from the Daleckii-Krein
//     formula in the principal frame of b: (Q^T d ln(b) Q)_ij = L_ij (Q^T db Q)_ij, L_ii =
//     1 / b_i and L_12 = (ln b_1 - ln b_2) / (b_1 - b_2).
//   Neo-Hookean with compaction point (total, b = F F^T): tau = G (b - I) + f(J) I, so
//     dtau = G db + J f'(J) tr(b^-1 db) / 2 I.
//   Cauchy-Hencky (total): tau = J s(eps), s the Hencky map read as Cauchy stress, so
//     dtau = J tr(b^-1 db) / 2 s + J s(d eps).
// Drucker-Prager has no tangent here yet (it comes with the plastic part of the scheme).
#pragma once

#include "physics/materials/material.hpp"

namespace otm {

// Whether the model has a tangent (all but Drucker-Prager).
bool has_stress_derivative(const Material& m);

// dtau at b in the direction db (db.zz ignored: it is 0 in plane strain). For the state-based
// Hencky b is the elastic b^e with its b_zz; for the total models b = F F^T with b_zz = 1.
SymTensor kirchhoff_stress_derivative(const Material& m, const SymTensor& b, const SymTensor& db);

// The log strain's derivative alone, d eps = d ln(b)[db] / 2 (in-plane; d eps_zz = 0).
SymTensor log_strain_derivative(const SymTensor& b, const SymTensor& db);

}  // namespace otm
