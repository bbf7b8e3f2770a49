#include "core/fields.hpp"

#include <utility>

#include "core/format.hpp"

namespace otm {

void Nodes::resize(std::size_t n) {
  count = n;
  for (Array* a : arrays()) a->assign(n, 0.0);
}

DofArrays dof_arrays(Nodes& n) {
  return {{&n.ux, &n.uy, &n.wx, &n.wy},
          {&n.dux, &n.duy, &n.dwx, &n.dwy},
          {&n.vx, &n.vy, &n.wvx, &n.wvy},
          {&n.ax, &n.ay, &n.wax, &n.way}};
}

std::vector<const Array*> Nodes::arrays() const {
  std::vector<const Array*> all = {&x,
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
                                   &drag};
  for (auto* group : {&force, &external_force, &reaction})
    for (const Array& a : *group) all.push_back(&a);
  return all;
}

std::vector<const Array*> Points::arrays() const {
  return {&x,
          &y,
          &x0,
          &y0,
          &volume,
          &volume0,
          &Fxx,
          &Fxy,
          &Fyx,
          &Fyy,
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
          &reuse_age,
          &solved_inverse_covariance_xx,
          &solved_inverse_covariance_xy,
          &solved_inverse_covariance_yy,
          &solved_metric_xx,
          &solved_metric_xy,
          &solved_metric_yy,
          &metric_xx,
          &metric_xy,
          &metric_yy,
          &reference_stretch_xx,
          &reference_stretch_xy,
          &reference_stretch_yy,
          &be_xx,
          &be_yy,
          &be_zz,
          &be_xy,
          &cohesion,
          &plastic_strain,
          &preconsolidation,
          &dFxx,
          &dFxy,
          &dFyx,
          &dFyy};
}

namespace {

// The mutable view of a const listing of one's own arrays.
std::vector<Array*> mutable_arrays(const std::vector<const Array*>& arrays) {
  std::vector<Array*> out;
  out.reserve(arrays.size());
  for (const Array* a : arrays) out.push_back(const_cast<Array*>(a));
  return out;
}

}  // namespace

std::vector<Array*> Nodes::arrays() {
  return mutable_arrays(std::as_const(*this).arrays());
}
std::vector<Array*> Points::arrays() {
  return mutable_arrays(std::as_const(*this).arrays());
}

void Points::resize(std::size_t n) {
  count = n;
  for (Array* a : arrays()) a->assign(n, 0.0);
  for (Array* a : {&Fxx, &Fyy, &J, &be_xx, &be_yy, &be_zz, &dFxx, &dFyy, &reference_stretch_xx,
                   &reference_stretch_yy}) {
    a->assign(n, 1.0);
  }
  return_mode.assign(n, 0);
  reuse_age.assign(n, -1.0);
}

std::string point_label(const Points& points, std::size_t p) {
  return format("material point %zu at (%.6g, %.6g)", p, points.x[p], points.y[p]);
}

}  // namespace otm
