#include "physics/mixture.hpp"
#include "physics/permeability.hpp"
#include "step/phases.hpp"

namespace otm {

void update_pore_pressure(Points& points, const Array& delta_ln_J, const Array& delta_div_w,
                          double water_bulk, double grain_bulk) {
  const long np = static_cast<long>(points.count);
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    // Incremental form with the current Q (reference §6.4): the seed's
    // p = -Q (div u + div w) + p0 when Q is constant.
    const double Q = storage_modulus(points.porosity[p], water_bulk, grain_bulk);
    points.pore_pressure[p] -= Q * (delta_ln_J[p] + delta_div_w[p]);
    points.div_w[p] += delta_div_w[p];
  }
}

void update_pore_pressure_nodal(Points& points, const ShapeTable& s, const Settings& settings,
                                Scratch& scratch) {
  // s is still the table of the configuration at the step start.
  const long np = static_cast<long>(points.count);
  const long nn = static_cast<long>(scratch.node_pressure_increment.size());
  // The point increments dp = -Q(n) (d ln J + d div w), weighted by the point volume.
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    const double Q = storage_modulus(points.porosity[p], settings.water_bulk_modulus,
                                     settings.grain_bulk_modulus);
    scratch.pressure_increment_V[p] =
        -Q * (scratch.delta_ln_J[p] + scratch.delta_div_w[p]) * points.volume[p];
    points.div_w[p] += scratch.delta_div_w[p];
  }
  // Nodal projection dp_a = sum N dp V / sum N V.
#pragma omp parallel for schedule(static)
  for (long a = 0; a < nn; ++a) {
    scratch.node_pressure_increment[a] = nodal_average_of(
        s, static_cast<std::size_t>(a), scratch.pressure_increment_V.data(), points.volume.data());
  }
  // Interpolated back with the same shape functions: dp_p = sum N_a dp_a.
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    points.pore_pressure[p] +=
        interpolate_at(s, static_cast<std::size_t>(p), scratch.node_pressure_increment.data());
  }
}

void projection_weights(const Points& points, const Settings& settings, Array& fraction,
                        Array& weight, Array& compliance) {
  const long np = static_cast<long>(points.count);
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    const double Q = storage_modulus(points.porosity[p], settings.water_bulk_modulus,
                                     settings.grain_bulk_modulus);
    const double alpha = projected_fraction(Q, settings.fluctuation_modulus);
    fraction[p] = alpha;
    weight[p] = points.volume[p] * alpha;
    compliance[p] = points.volume[p] * alpha / Q;
  }
}

void update_pore_pressure_projected(Points& points, PressureParts& parts, const ShapeTable& s,
                                    const Settings& settings, Scratch& scratch) {
  // s is still the table of the configuration at the step start, as the weights are.
  const long np = static_cast<long>(points.count);
  const long nn = static_cast<long>(parts.nodal.size());
  // The point part takes the fluctuation's modulus (1 - alpha) Q of the current porosity, as
  // the plain update takes Q; the nodal part's strain is weighted by V alpha.
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    const double strain = scratch.delta_ln_J[p] + scratch.delta_div_w[p];
    const double alpha = scratch.projected_fraction[p];
    if (alpha < 1.0) {
      const double Q = storage_modulus(points.porosity[p], settings.water_bulk_modulus,
                                       settings.grain_bulk_modulus);
      const double increment = -(1.0 - alpha) * Q * strain;
      parts.local[p] += increment;
      points.pore_pressure[p] += increment;
    }
    scratch.projection_strain[p] = scratch.projection_weight[p] * strain;
    points.div_w[p] += scratch.delta_div_w[p];
  }
  // The lumped mixed pressure equation of each node, sum N V alpha (dp_b / Q + d e) = 0 with a
  // row-sum mass: dp_b = -sum N V alpha d e / sum N V alpha / Q, gathered in point order.
#pragma omp parallel for schedule(static)
  for (long a = 0; a < nn; ++a) {
    double strain = 0.0, compliance = 0.0;
    for (int k = s.node_offset[a]; k < s.node_offset[a + 1]; ++k) {
      const int e = s.node_entry[k], i = s.node_entry_point[k];
      strain += s.N[e] * scratch.projection_strain[i];
      compliance += s.N[e] * scratch.projection_compliance[i];
    }
    const double increment = compliance > 0.0 ? -strain / compliance : 0.0;
    scratch.node_pressure_increment[a] = increment;
    parts.nodal[a] += increment;
  }
  // The point pressure is state and takes the interpolated increment: interpolating the whole
  // nodal part through the functions of each step would remap it at every reconnect, and under
  // large strain that scatters the point pressures (docs/decisions/0014, "Increments").
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    double nodal = 0.0;
    for (int e = s.offset[p]; e < s.offset[p + 1]; ++e)
      nodal += s.N[e] * scratch.node_pressure_increment[s.node[e]];
    points.pore_pressure[p] += scratch.projected_fraction[p] * nodal;
  }
}

void update_permeability(Points& points, const PermeabilityLaw& law, double k0) {
  if (law.type == PermeabilityLaw::Type::constant) return;
  const long np = static_cast<long>(points.count);
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    points.permeability[p] = hydraulic_conductivity(law, k0, points.porosity0[p], points.J[p]);
  }
}

}  // namespace otm
