// The phases of a step that both schemes share (docs/method.md "The time loop"), in the total
// form of reference §6.4. Each loops over nodes or points with one OpenMP parallel-for and
// writes only the entries it owns; assembly onto nodes is a gather over the transpose of the
// shape table in a fixed order, so results do not depend on the thread count. The explicit
// step (schemes/explicit/explicit_step.hpp) runs them between its predictor and corrector, the
// implicit step (schemes/implicit/implicit_step.hpp) with the increments Newton converged to.
#pragma once

#include <vector>

#include "physics/materials/state_return.hpp"
#include "step/model.hpp"
#include "step/phase_timer.hpp"

namespace otm {

// 2. Nodes move by their increment; points by the interpolated increment (old shape functions).
void move(Nodes& nodes, Points& points, const ShapeTable& shape);
// 3. F <- (I + sum du_a (x) grad N_a) F, J, volume, porosity n = 1 - (1 - n0)/J (solid mass
//    balance); increments of ln J and div w (div w is left untouched when with_water is false:
//    dry single-phase runs); the incremental gradient Delta F is composed into Points::dF* for
//    phase 7.
//    The LME metric of a deformation-following kind is pushed forward, B <- dF^-T B dF^-1.
//    With push_shape (LME reuse, LmeSettings::reuse_tolerance) the points' shape-function
//    gradients are pushed forward too, grad N <- dF^-T grad N, with the multiplier and the
//    solve's covariance and metric, for the reconnect that may keep them.
void deform(Points& points, const Nodes& nodes, ShapeTable& shape, Array& delta_ln_J,
            Array& delta_div_w, bool with_water = true, LmeMetric metric = LmeMetric::isotropic,
            bool push_shape = false);
// 2 and 3 in one pass over the shape table, with the results of move() then deform().
void move_and_deform(Nodes& nodes, Points& points, ShapeTable& shape, Array& delta_ln_J,
                     Array& delta_div_w, bool with_water, LmeMetric metric, bool push_shape);
// 3' (solver.volume_smoothing = "nodal"): the step's volume changes d ln J projected onto the
//    nodes with the shape functions of the step start, dT_a = sum N d ln J V / sum N V, and
//    interpolated back; each point's F and dF are scaled in plane so that their step's d ln J
//    is the interpolated one (F-bar), and J, V and n follow. A uniform d ln J is kept exactly.
void smooth_volume_change(Points& points, const ShapeTable& shape, Array& delta_ln_J,
                          Scratch& scratch);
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
// 4''. The same with solver.pressure_smoothing = "projection" (docs/method.md "Pore-pressure
//    stabilisation"): the pressure in two parts (State::pressure_parts), a point part that
//    takes dp = -(1 - alpha) Q (d ln J + d div w) and a nodal part from the lumped mixed
//    equation sum N V alpha (dp_b / Q + d ln J + d div w) = 0; p = p0 + point part + alpha sum
//    N (nodal part). The shape functions and the weights (projection_weights, taken before
//    phase 3) are those of the step start.
// Per point alpha = Q / (Q + M_f), the weight V alpha and the compliance V alpha / Q (arrays
// sized to the points).
void projection_weights(const Points& points, const Settings& settings, Array& fraction,
                        Array& weight, Array& compliance);
void update_pore_pressure_projected(Points& points, PressureParts& parts, const ShapeTable& shape,
                                    const Settings& settings, Scratch& scratch);
//    With a deformation-dependent permeability law, k of every point from its new J.
void update_permeability(Points& points, const PermeabilityLaw& law, double k0);
// 5. Neighbours within the support radius and LME functions at the new positions (and the
//    consistent-integration correction with them); counts the reconnect-fallback point-steps.
void reconnect(State& state, const Settings& settings, const Boundaries& boundaries);
// 6. Mixture density and the four lumped nodal quantities of §6.4; in a dry run the dry
//    density (1 - n) rho_s and the nodal mass only.
void lump_masses(State& state, const Settings& settings, Scratch& scratch);
//    Its first part: the mixture (dry) density and the point quantities that are lumped.
void point_masses(Points& points, const Settings& settings, Scratch& scratch);
// 7. Effective Cauchy stress from the material (state-based models: the point state advances by
//    Points::dF*, which is reset to I); the point stress resultants for the gather; per-point
//    plastic dissipation of the step. With committed returns (a state-based model's, one per
//    point: the implicit scheme's converged iterate), each point takes its return as it is
//    instead of running the return map again on Points::dF*, whose summation differs from the
//    residual's in the last bits and could put a point on another branch.
void effective_stress(Points& points, const Settings& settings, Caches& caches, Scratch& scratch,
                      const std::vector<StateReturn>* committed = nullptr);
//    The stress resultants V (sigma' - p I), V p of phase 7 alone, from the points' stress and
//    pressure.
void stress_resultants(const Points& points, bool with_water, Caches& caches);
// 8. Nodal forces (gather + tractions + body forces) and the per-node 2x2 solve with the drag
//    at wdot_pred + drag_gamma dt wddot; prescribed components on the right-hand side; the
//    mass damping -alpha M v at the predicted velocities if Settings::mass_damping > 0.
//    t is the time at the end of the step. Returns false if a non-finite value appeared.
bool accelerations(State& state, const Settings& settings, const Boundaries& boundaries,
                   const Caches& caches, Scratch& scratch, double t, double dt);
inline bool accelerations(Model& m, double t, double dt) {
  return accelerations(m.state, m.settings, m.boundaries, m.caches, m.scratch, t, dt);
}
// 6 and 8 in one gather over the transpose: the lumped quantities of lump_masses and then the
// accelerations, with the results of lump_masses() then accelerations() (phase 7 in between
// reads no nodal mass).
bool lump_masses_and_accelerations(State& state, const Settings& settings,
                                   const Boundaries& boundaries, const Caches& caches,
                                   Scratch& scratch, double t, double dt);

// Phases 2-7 with the step's nodal increments in Nodes::du*, dw*: move, deform, pore pressure
// and permeability, reconnect, lump masses, effective stress; each phase's wall time is added
// to `seconds`. A stage with other settings (a quasi-static step) passes its own.
// With committed returns, phase 7 commits them (effective_stress). Without lump, phase 6 is
// left to the caller (lump_masses_and_accelerations).
void advance_configuration(State& state, const Settings& settings, const Boundaries& boundaries,
                           Caches& caches, Scratch& scratch, PhaseSeconds& seconds,
                           const std::vector<StateReturn>* committed = nullptr, bool lump = true);
inline void advance_configuration(Model& m, PhaseSeconds& seconds,
                                  const std::vector<StateReturn>* committed = nullptr,
                                  bool lump = true) {
  advance_configuration(m.state, m.settings, m.boundaries, m.caches, m.scratch, seconds, committed,
                        lump);
}

// Phases 5-7 at the initial configuration: shape table, masses and stress (the initial
// accelerations follow from accelerations() once dt is known).
void initialise(Model& m);

// The caches of a model whose state was just restored (a resumed run), bit for bit as the
// step that wrote the state left them.
void rebuild_caches(Model& m);

}  // namespace otm
