#include "step/phases.hpp"

namespace otm {

void advance_configuration(State& state, const Settings& settings, const Boundaries& boundaries,
                           Caches& caches, Scratch& scratch, PhaseSeconds& seconds,
                           const std::vector<StateReturn>* committed, bool lump) {
  const bool projection =
      !settings.dry && settings.pressure_projection && !settings.hold_pore_pressure;
  if (projection)  // the weights of the step start: volumes and porosities before phase 3
    timed(seconds, kPorePressure, [&] {
      projection_weights(state.points, settings, scratch.projected_fraction,
                         scratch.projection_weight, scratch.projection_compliance);
    });
  // Phases 2 and 3 in one pass over the shape table, booked as deform.
  timed(seconds, kDeform, [&] {
    move_and_deform(state.nodes, state.points, state.shape, scratch.delta_ln_J, scratch.delta_div_w,
                    !settings.dry, settings.lme.metric, settings.lme.reuse_tolerance > 0.0);
  });
  if (settings.volume_smoothing)
    timed(seconds, kDeform,
          [&] { smooth_volume_change(state.points, state.shape, scratch.delta_ln_J, scratch); });
  if (!settings.dry) {  // dry: p stays 0
    timed(seconds, kPorePressure, [&] {
      if (settings.hold_pore_pressure) {
        // drained settling of the geostatic stage: p held, the porosity follows J (deform)
      } else if (projection) {
        update_pore_pressure_projected(state.points, state.pressure_parts, state.shape, settings,
                                       scratch);
      } else if (settings.nodal_pressure_smoothing) {
        update_pore_pressure_nodal(state.points, state.shape, settings, scratch);
      } else {
        update_pore_pressure(state.points, scratch.delta_ln_J, scratch.delta_div_w,
                             settings.water_bulk_modulus, settings.grain_bulk_modulus);
      }
      update_permeability(state.points, settings.permeability_law, settings.permeability0);
    });
  }
  timed(seconds, kReconnect, [&] { reconnect(state, settings, boundaries); });
  if (lump) timed(seconds, kLumpMasses, [&] { lump_masses(state, settings, scratch); });
  timed(seconds, kEffectiveStress,
        [&] { effective_stress(state.points, settings, caches, scratch, committed); });
}

void initialise(Model& m) {
  reconnect(m.state, m.settings, m.boundaries);
  lump_masses(m.state, m.settings, m.scratch);
  effective_stress(m.state.points, m.settings, m.caches, m.scratch);
}

void rebuild_caches(Model& m) {
  stress_resultants(m.state.points, !m.settings.dry, m.caches);
}

}  // namespace otm
