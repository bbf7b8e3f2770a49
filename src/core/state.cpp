#include "core/state.hpp"

namespace otm {

void Nodes::resize(std::size_t n) {
  count = n;
  for (Array* a : {&x,
                   &y,
                   &x0,
                   &y0,
                   &ux,
                   &uy,
                   &wx,
                   &wy,
                   &vx,
                   &vy,
                   &wvx,
                   &wvy,
                   &ax,
                   &ay,
                   &wax,
                   &way,
                   &dux,
                   &duy,
                   &dwx,
                   &dwy,
                   &mass_mixture,
                   &mass_water,
                   &mass_water_over_n,
                   &drag}) {
    a->assign(n, 0.0);
  }
  for (int d = 0; d < 4; ++d) {
    force[d].assign(n, 0.0);
    external_force[d].assign(n, 0.0);
    reaction[d].assign(n, 0.0);
  }
}

void Points::resize(std::size_t n) {
  count = n;
  for (Array* a : {&x,
                   &y,
                   &x0,
                   &y0,
                   &volume,
                   &volume0,
                   &Fxy,
                   &Fyx,
                   &J,
                   &porosity,
                   &porosity0,
                   &density,
                   &permeability,
                   &pore_pressure,
                   &pore_pressure0,
                   &sxx,
                   &syy,
                   &szz,
                   &sxy,
                   &div_w,
                   &lambda_x,
                   &lambda_y,
                   &be_xy,
                   &cohesion,
                   &plastic_strain,
                   &dFxy,
                   &dFyx,
                   &metric_xx,
                   &metric_xy,
                   &metric_yy,
                   &reference_stretch_xy}) {
    a->assign(n, 0.0);
  }
  for (Array* a : {&Fxx, &Fyy, &J, &be_xx, &be_yy, &be_zz, &dFxx, &dFyy, &reference_stretch_xx,
                   &reference_stretch_yy}) {
    a->assign(n, 1.0);
  }
  return_mode.assign(n, 0);
}

}  // namespace otm
