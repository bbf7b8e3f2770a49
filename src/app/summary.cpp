#include "app/summary.hpp"

#include <omp.h>

#include <nlohmann/json.hpp>

#include "core/peak_memory.hpp"
#include "io/atomic_file.hpp"

namespace otm {

void write_summary(const std::string& dir, const RunRecord& r) {
  const Model& m = r.model;
  const EnergyBalance& e = r.energy;
  nlohmann::ordered_json summary;
  summary["status"] = r.result.status;
  summary["message"] = r.result.message;
  summary["scene"] = r.scene.file;
  summary["steps"] = m.state.step;
  summary["time"] = m.state.time;
  r.scheme.summarise(summary);
  summary["points"] = m.state.points.count;
  summary["nodes"] = m.state.nodes.count;
  summary["threads"] = omp_get_max_threads();
  summary["wall_seconds"] = r.wall_seconds;
  summary["peak_memory_bytes"] = peak_resident_bytes();
  const RunCounters& c = r.counters;
  summary["loop_seconds"] = c.loop_seconds;
  const double point_steps = static_cast<double>(c.point_steps);
  summary["point_steps_per_second"] = c.loop_seconds > 0 ? point_steps / c.loop_seconds : 0.0;
  summary["ns_per_point_step"] = c.point_steps > 0 ? 1e9 * c.loop_seconds / point_steps : 0.0;
  nlohmann::ordered_json phases;
  for (const Phase k : r.scheme.phases()) phases[kPhaseNames[k]] = c.phase_seconds[k];
  for (const Phase k : loop_phases()) phases[kPhaseNames[k]] = c.phase_seconds[k];
  summary["phase_seconds"] = phases;
  summary["neighbour_rebuilds"] = m.state.search.rebuilds();
  summary["candidate_list_builds"] = m.state.candidates.builds();
  summary["reused_point_steps"] = m.state.reused_point_steps;
  summary["reconnect_fallback_point_steps"] = m.state.reconnect_fallback_point_steps;
  summary["first_reconnect_fallback_step"] = m.state.first_reconnect_fallback_step;
  // The keys of these two before they were renamed, kept for one release (docs/method.md
  // "The reconnect fallback").
  summary["lme_extended_point_steps"] = m.state.reconnect_fallback_point_steps;
  summary["lme_first_extended_step"] = m.state.first_reconnect_fallback_step;
  summary["energy"] = {{"kinetic", e.kinetic},
                       {"stored", e.stored},
                       {"drag_dissipation", e.drag_dissipation},
                       {"plastic_dissipation", e.plastic_dissipation},
                       {"damping_dissipation", e.damping_dissipation},
                       {"external_work", e.external_work},
                       {"initial_pore_pressure_work", e.initial_pore_pressure_work},
                       {"absorbed", e.absorbed},
                       {"initial", e.initial},
                       {"residual", e.residual()},
                       {"budget", e.input},
                       {"level", e.level()},
                       {"balance_error", e.relative_error()},
                       {"balance_error_level", e.level_error()}};
  if (r.scheme.has_numerical_dissipation()) {
    // Newmark's own loss (docs/implicit.md), one of the dissipations in the residual.
    summary["energy"]["numerical_dissipation"] = e.numerical_dissipation;
  }
  // The pores' guard's record (saturated runs, after each step): null if none.
  if (const SmallestPorosity& n = r.smallest_porosity; n.point >= 0)
    summary["smallest_porosity"] = {
        {"porosity", n.porosity}, {"point", n.point}, {"time", n.time}, {"step", n.step}};
  else
    summary["smallest_porosity"] = nullptr;
  if (const auto& g = r.geostatic) {
    const bool is_static = g->method == GeostaticSpec::Settling::static_;
    nlohmann::ordered_json& state = summary["initial_state"];
    state = {{"type", "geostatic"},           {"method", is_static ? "static" : "damped"},
             {"water_table", g->water_table}, {"K0", g->K0},
             {"converged", g->converged},     {"wall_seconds", g->wall_seconds}};
    if (is_static) {
      state["newton"] = {{"load_steps", g->load_steps},
                         {"load_step_retries", g->load_step_retries},
                         {"equilibrium_passes", g->equilibrium_passes},
                         {"iterations", g->newton_iterations},
                         {"equilibrium_residual", g->equilibrium_residual}};
    } else {
      state["settling_steps"] = g->settling_steps;
      state["settling_time"] = g->settling_time;
      state["min_time"] = g->min_time;
      state["max_velocity"] = g->max_velocity;
      state["dt"] = g->dt;
    }
  }
  summary["probes"] = r.probes.summary(m);
  write_atomically(dir + "/summary.json", summary.dump(2) + "\n");
}

}  // namespace otm
