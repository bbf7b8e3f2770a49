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
//    their velocity. Writes u, w, their increments and predicted velocities (u only when
//    dof_count is 2: dry single-phase runs).
void predict(Nodes& nodes, const Boundaries& boundaries, double t, double dt, int dof_count = 4);
// 2. Nodes move by their increment; points by the interpolated increment (old shape functions).
void move(Nodes& nodes, Points& points, const ShapeTable& shape);
// 3. F <- (I + sum du_a (x) grad N_a) F, J, volume, porosity n = 1 - (1 - n0)/J (solid mass
//    balance); increments of ln J and div w (div w is left untouched when with_water is false:
//    dry single-phase runs); the incremental gradient Delta F is composed into Points::dF* for
//    phase 7.
//    The LME metric of a deformation-following kind is pushed forward, B <- dF^-T B dF^-1.
void deform(Points& points, const Nodes& nodes, const ShapeTable& shape, Array& delta_ln_J,
            Array& delta_div_w, bool with_water = true, LmeMetric metric = LmeMetric::isotropic);
// 4. Pore pressure dp = -Q(n) (d ln J + d div w) with the porosity of phase 3. In the drained
//    settling of the geostatic stage (Settings::hold_pore_pressure) p is held instead.
void update_pore_pressure(Points& points, const Array& delta_ln_J, const Array& delta_div_w,
                          double water_bulk, double grain_bulk);
// 4'. The same with solver.pressure_smoothing = "nodal": the point increments dp are projected
//    onto the nodes with the shape functions of the step start, dp_a = sum N dp V / sum N V,
//    and interpolated back, dp_p = sum N_a dp_a (a nodal average of the volumetric response
//    that removes the checkerboard mode of equal-order u-w near the undrained limit).
void update_pore_pressure_nodal(Points& points, const ShapeTable& shape, const Settings& settings,
                                Scratch& scratch);
//    With a deformation-dependent permeability law, k of every point from its new J.
void update_permeability(Points& points, const PermeabilityLaw& law, double k0);
// 5. Neighbours within the support radius and LME functions at the new positions (and the
//    consistent-integration correction with them); counts the reconnect-fallback point-steps.
void reconnect(State& state, const Settings& settings, const Boundaries& boundaries);
// 6. Mixture density and the four lumped nodal quantities of §6.4; in a dry run the dry
//    density (1 - n) rho_s and the nodal mass only.
void lump_masses(State& state, const Settings& settings, Scratch& scratch);
// 7. Effective Cauchy stress from the material (state-based models: the point state advances by
//    Points::dF*, which is reset to I); point stress resultants for the gather; per-point
//    plastic dissipation of the step.
void effective_stress(Points& points, const Settings& settings, Scratch& scratch);
//    The stress resultants V (sigma' - p I), V p of phase 7 alone, from the points' stress and
//    pressure (the next step's critical-dt estimate reads them; a resumed run recomputes them).
void stress_resultants(const Points& points, bool with_water, Scratch& scratch);
// 8. Nodal forces (gather + tractions + body forces) and the per-node 2x2 solve with the drag
//    at wdot_pred + drag_gamma dt wddot; prescribed components on the right-hand side; the
//    mass damping -alpha M v at the predicted velocities if Settings::mass_damping > 0.
//    t is the time at the end of the step. Returns false if a non-finite value appeared.
bool accelerations(State& state, const Settings& settings, const Boundaries& boundaries,
                   Scratch& scratch, double t, double dt);
inline bool accelerations(Model& m, double t, double dt) {
  return accelerations(m.state, m.settings, m.boundaries, m.scratch, t, dt);
}
// 9. Newmark corrector (u only when dof_count is 2).
void correct(Nodes& nodes, const Boundaries& boundaries, double dt, int dof_count = 4);

// Phases 2-7 with the step's nodal increments in Nodes::du*, dw*: move, deform, pore pressure
// and permeability, reconnect, lump masses, effective stress. The explicit step runs it between
// predictor and solve; the implicit step with the increments Newton converged to.
void advance_configuration(State& state, const Settings& settings, const Boundaries& boundaries,
                           Scratch& scratch, PhaseSeconds& seconds);

// One whole step from state.time to state.time + dt; adds the seconds of each phase to
// `seconds`. A dry model (Settings::dry) skips all w work: no w predictor/corrector, no div w,
// no pore pressure phase, no water masses or drag, and a scalar solve per node and direction.
// Returns false if a non-finite value appeared.
bool explicit_step(State& state, const Settings& settings, const Boundaries& boundaries,
                   Scratch& scratch, double dt, PhaseSeconds& seconds);
inline bool explicit_step(Model& m, double dt, PhaseSeconds& seconds) {
  return explicit_step(m.state, m.settings, m.boundaries, m.scratch, dt, seconds);
}

// Phases 5-7 at the initial configuration: shape table, masses and stress (the initial
// accelerations follow from accelerations() once dt is known).
void initialise(State& state, const Settings& settings, const Boundaries& boundaries,
                Scratch& scratch);
inline void initialise(Model& m) {
  initialise(m.state, m.settings, m.boundaries, m.scratch);
}

}  // namespace otm
