#include "solver/model.hpp"

#include "physics/mixture.hpp"

namespace otm {

namespace {

Material make_material(const SoilSpec& soil) {
  switch (soil.model) {
    case SoilSpec::Model::hencky:
      return Hencky{soil.lame_lambda, soil.shear_modulus};
    case SoilSpec::Model::neo_hookean_compaction:
      return NeoHookeanCompaction{soil.lame_lambda, soil.shear_modulus, soil.porosity};
    case SoilSpec::Model::hencky_cauchy:
      return HenckyCauchy{soil.lame_lambda, soil.shear_modulus};
    case SoilSpec::Model::drucker_prager: {
      DruckerPragerParameters q;
      q.bulk_modulus = soil.lame_lambda + 2.0 * soil.shear_modulus / 3.0;
      q.shear_modulus = soil.shear_modulus;
      q.cohesion = soil.cohesion;
      q.hardening = soil.hardening;
      q.friction_angle = soil.friction_angle;
      q.dilatancy_angle = soil.dilatancy_angle;
      q.cone = soil.cone;
      return DruckerPrager::from(q);
    }
  }
  return Hencky{soil.lame_lambda, soil.shear_modulus};
}

double drag_gamma(SolverSpec::Drag drag) {
  switch (drag) {
    case SolverSpec::Drag::explicit_:
      return 0.0;
    case SolverSpec::Drag::trapezoidal:
      return 0.5;
    case SolverSpec::Drag::backward_euler:
      return 1.0;
  }
  return 0.5;
}

}  // namespace

double base_acceleration_at(const Model& m, double t) {
  if (!m.base_acceleration) return 0.0;
  return m.base_acceleration->amplitude * m.base_acceleration->time_function(t);
}

Model build_model(const Scene& scene, const Discretisation& mesh) {
  Model m;
  const std::size_t nn = mesh.node_x.size(), np = mesh.point_x.size();

  m.nodes.resize(nn);
  m.nodes.x = m.nodes.x0 = mesh.node_x;
  m.nodes.y = m.nodes.y0 = mesh.node_y;

  Points& p = m.points;
  p.resize(np);
  p.x = p.x0 = mesh.point_x;
  p.y = p.y0 = mesh.point_y;
  p.volume = p.volume0 = mesh.point_volume;
  p.porosity.assign(np, scene.soil.porosity);
  p.porosity0 = p.porosity;
  const double water_density = scene.has_water ? scene.water.density : 0.0;  // dry: no water
  p.density.assign(np,
                   mixture_density(scene.soil.porosity, water_density, scene.soil.solid_density));
  p.permeability.assign(np, scene.water.permeability);
  p.pore_pressure.assign(np, scene.initial_pore_pressure);
  p.pore_pressure0 = p.pore_pressure;

  m.lme.gamma = scene.lme.gamma;
  m.lme.tolerance = scene.lme.tolerance;
  m.lme.spacing = mesh.spacing;
  const double radius = m.lme.support_radius();
  m.search = NeighbourSearch(scene.lme.search == LmeSpec::Search::kd_tree
                                 ? NeighbourSearch::Method::kd_tree
                                 : NeighbourSearch::Method::cell_list,
                             radius, scene.lme.skin * radius);

  m.material = make_material(scene.soil);
  m.dry = !scene.has_water;
  m.water_density = water_density;
  if (const auto* dp = std::get_if<DruckerPrager>(&m.material)) p.cohesion.assign(np, dp->c0);
  m.solid_density = scene.soil.solid_density;
  m.water_bulk_modulus = scene.water.bulk_modulus;
  m.grain_bulk_modulus = scene.soil.grain_bulk_modulus;
  m.gravity = scene.gravity;
  m.base_acceleration = scene.base_acceleration;
  m.drag_gamma = drag_gamma(scene.solver.drag);
  m.nodal_pressure_smoothing =
      scene.solver.pressure_smoothing == SolverSpec::PressureSmoothing::nodal;
  m.permeability_law = scene.water.permeability_law;
  m.permeability0 = scene.water.permeability;
  m.mass_damping = scene.solver.mass_damping;

  for (const auto& [name, bc] : scene.boundaries) {
    const BoundaryMesh& boundary = mesh.boundaries.at(name);
    for (int d = 0; d < 4; ++d) {
      const ComponentBC& c = bc.dof[d];
      if (c.kind == ComponentBC::Kind::free) continue;
      int index = -1;  // fixed
      if (c.kind == ComponentBC::Kind::velocity) {
        index = static_cast<int>(m.prescribed_velocities.size());
        m.prescribed_velocities.push_back({c.velocity, c.time_function});
      }
      for (int a : boundary.nodes) {
        // Where boundaries meet, a fixed component wins over a prescribed velocity.
        const bool already_fixed = m.nodes.constraint[d][a] == Constraint::prescribed &&
                                   m.nodes.prescribed_index[d][a] == -1;
        m.nodes.constraint[d][a] = Constraint::prescribed;
        if (!already_fixed) m.nodes.prescribed_index[d][a] = index;
      }
    }
    if (bc.pore_pressure && *bc.pore_pressure != 0.0) {
      m.pore_pressure_boundaries.push_back({boundary.segments, *bc.pore_pressure});
    }
  }
  for (const LoadSpec& load : scene.loads) {
    m.loads.push_back(
        {mesh.boundaries.at(load.boundary).segments, load.traction, load.time_function});
  }

  for (Array* a :
       {&m.delta_ln_J, &m.delta_div_w, &m.point_mass, &m.point_water_mass,
        &m.point_water_mass_over_n, &m.point_drag, &m.total_stress_xx_V, &m.total_stress_yy_V,
        &m.total_stress_xy_V, &m.pore_pressure_V, &m.plastic_dissipation}) {
    a->assign(np, 0.0);
  }
  m.drag_force[0].assign(nn, 0.0);
  m.drag_force[1].assign(nn, 0.0);
  if (m.nodal_pressure_smoothing) {
    m.pressure_increment_V.assign(np, 0.0);
    m.node_pressure_increment.assign(nn, 0.0);
  }
  for (Array& f : m.damping_force) f.assign(nn, 0.0);
  return m;
}

}  // namespace otm
