#include "step/scratch.hpp"

#include "step/caches.hpp"

namespace otm {

void Scratch::resize(std::size_t np, std::size_t nn, bool nodal_pressure_smoothing,
                     bool pressure_projection, bool volume_smoothing) {
  for (Array* a : {&delta_ln_J, &delta_div_w, &point_mass, &point_water_mass,
                   &point_water_mass_over_n, &point_drag, &plastic_dissipation}) {
    a->assign(np, 0.0);
  }
  if (nodal_pressure_smoothing) {
    pressure_increment_V.assign(np, 0.0);
    node_pressure_increment.assign(nn, 0.0);
  }
  if (pressure_projection) {
    for (Array* a :
         {&projected_fraction, &projection_weight, &projection_compliance, &projection_strain})
      a->assign(np, 0.0);
    node_pressure_increment.assign(nn, 0.0);
  }
  if (volume_smoothing) {
    start_volume.assign(np, 0.0);
    volume_change_V.assign(np, 0.0);
    node_volume_change.assign(nn, 0.0);
  }
  for (Array& f : drag_force) f.assign(nn, 0.0);
  for (Array& f : damping_force) f.assign(nn, 0.0);
  for (Array& f : dashpot_force) f.assign(nn, 0.0);
}

void Caches::resize(std::size_t np) {
  for (Array* a : {&total_stress_xx_V, &total_stress_yy_V, &total_stress_xy_V, &pore_pressure_V})
    a->assign(np, 0.0);
}

}  // namespace otm
