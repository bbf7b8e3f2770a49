// The seed's explicit algorithm (slide "Explicit algorithm"), one function per phase, in the
// total form of reference §6.4. Each phase loops over nodes or points with one OpenMP
// parallel-for and writes only the entries it owns; assembly onto nodes is a gather over the
// transpose of the shape table in a fixed order, so results do not depend on the thread count.
#pragma once

#include <array>

#include "solver/model.hpp"

namespace otm {

enum Phase : int {
  kPredict,
  kMove,
  kDeform,
  kPorePressure,
  kReconnect,
  kLumpMasses,
  kEffectiveStress,
  kAccelerations,
  kCorrect,
  kPhaseCount
};
inline constexpr std::array<const char*, kPhaseCount> kPhaseNames = {
    "predict",          "move",          "deform", "pore_pressure", "reconnect", "lump_masses",
    "effective_stress", "accelerations", "correct"};

using PhaseSeconds = std::array<double, kPhaseCount>;

// 1. Newmark predictor (gamma = 1/2, beta = 0) for u and w; prescribed components follow
//    their velocity. Writes u, w, their increments and predicted velocities.
void predict(Nodes& nodes, const std::vector<PrescribedVelocity>& prescribed, double t, double dt);
// 2. Nodes move by their increment; points by the interpolated increment (old shape functions).
void move(Nodes& nodes, Points& points, const ShapeTable& shape);
// 3. F <- (I + sum du_a (x) grad N_a) F, J, volume; increments of ln J and div w; the
//    incremental gradient Delta F is composed into Points::dF* for phase 7.
void deform(Points& points, const Nodes& nodes, const ShapeTable& shape, Array& delta_ln_J,
            Array& delta_div_w);
// 4. Porosity n = 1 - (1 - n0)/J and pore pressure dp = -Q(n) (d ln J + d div w).
void update_pore_pressure(Points& points, const Array& delta_ln_J, const Array& delta_div_w,
                          double water_bulk, double grain_bulk);
// 4'. Drained settling (Model::hold_pore_pressure): porosity only, pore pressure held.
void update_porosity(Points& points);
// 5. Neighbours within the support radius and LME functions at the new positions.
void reconnect(Model& m);
// 6. Mixture density and the four lumped nodal quantities of §6.4.
void lump_masses(Model& m);
// 7. Effective Cauchy stress from the material (state-based models: the point state advances by
//    Points::dF*, which is reset to I); point stress resultants for the gather; per-point
//    plastic dissipation of the step.
void effective_stress(Model& m);
// 8. Nodal forces (gather + tractions + body forces) and the per-node 2x2 solve with the drag
//    at wdot_pred + drag_gamma dt wddot; prescribed components on the right-hand side; the
//    mass damping -alpha M v at the predicted velocities if Model::mass_damping > 0.
//    t is the time at the end of the step. Returns false if a non-finite value appeared.
bool accelerations(Model& m, double t, double dt);
// 9. Newmark corrector.
void correct(Nodes& nodes, double dt);

// One whole step from m.time to m.time + dt; adds the seconds of each phase to `seconds`.
// Returns false if a non-finite value appeared.
bool explicit_step(Model& m, double dt, PhaseSeconds& seconds);

// Phases 5-7 at the initial configuration: shape table, masses and stress (the initial
// accelerations follow from accelerations() once dt is known).
void initialise(Model& m);

}  // namespace otm
