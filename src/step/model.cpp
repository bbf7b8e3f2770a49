#include "step/model.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/integration_correction.hpp"
#include "physics/mixture.hpp"

namespace otm {

namespace {

// Node pairs of two tied boundaries at equal initial elevation (within 1e-3 h), in order of
// increasing elevation. Throws SceneError if the boundaries do not pair up node by node.
std::vector<std::array<int, 2>> tie_by_elevation(const Scene& scene, const Discretisation& mesh,
                                                 std::size_t index) {
  const auto& names = scene.tied[index];
  const std::string where = scene.file + ": tied." + std::to_string(index) + ": ";
  std::array<std::vector<int>, 2> nodes;
  for (int k = 0; k < 2; ++k) {
    const auto found = mesh.boundaries.find(names[k]);
    if (found == mesh.boundaries.end())
      throw SceneError(where + "\"" + names[k] + "\" is not a boundary of the mesh");
    nodes[k] = found->second.nodes;
    std::stable_sort(nodes[k].begin(), nodes[k].end(),
                     [&](int a, int b) { return mesh.node_y[a] < mesh.node_y[b]; });
  }
  if (nodes[0].size() != nodes[1].size())
    throw SceneError(where + "\"" + names[0] + "\" has " + std::to_string(nodes[0].size()) +
                     " nodes and \"" + names[1] + "\" " + std::to_string(nodes[1].size()) +
                     "; tied boundaries need one node of each at every elevation");
  const double tolerance = 1e-3 * mesh.spacing;
  std::vector<std::array<int, 2>> pairs;
  for (std::size_t i = 0; i < nodes[0].size(); ++i) {
    const int a = nodes[0][i], b = nodes[1][i];
    if (std::abs(mesh.node_y[a] - mesh.node_y[b]) > tolerance || a == b) {
      std::ostringstream s;
      s.precision(10);
      s << where << "node at y = " << mesh.node_y[a] << " on \"" << names[0]
        << "\" has no partner at the same elevation on \"" << names[1]
        << "\" (nearest in order: y = " << mesh.node_y[b]
        << "); allowed boundaries whose nodes match within 1e-3 h";
      throw SceneError(s.str());
    }
    pairs.push_back({a, b});
  }
  return pairs;
}

// Modified Cam-Clay's floor of p'_c as a fraction of soil.reference_pressure (p'_c0, or the
// largest initial p'_c of a geostatic body): a point that dilates on the dry side softens
// towards it and then flows on its smallest ellipse (modified_cam_clay.hpp).
constexpr double kMinimumPreconsolidationFraction = 1e-4;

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
      q.residual_cohesion = soil.residual_cohesion;
      q.friction_angle = soil.friction_angle;
      q.dilatancy_angle = soil.dilatancy_angle;
      q.cone = soil.cone;
      return DruckerPrager::from(q);
    }
    case SoilSpec::Model::modified_cam_clay: {
      ModifiedCamClay clay;
      clay.lambda_star = soil.lambda_star;
      clay.kappa_star = soil.kappa_star;
      clay.critical_state_ratio = soil.critical_state_ratio;
      clay.shear_modulus = soil.shear_modulus;
      // p'_ref only sets the origin of eps^e: b^e comes from the initial stress through the
      // same law, and neither the stress nor the stored energy kappa* p' depends on it.
      clay.reference_pressure = soil.reference_pressure;
      clay.minimum_preconsolidation = kMinimumPreconsolidationFraction * soil.reference_pressure;
      return clay;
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

// "initial.effective_stress": every point's elastic state b^e holds the uniform stress (J = 1,
// so Kirchhoff and Cauchy agree), and the elastic metric's reference follows it, as the
// geostatic stage's reset does. A Drucker-Prager start outside the cone is bad input.
void apply_initial_effective_stress(Points& p, const Material& material, const Scene& scene,
                                    const LmeSettings& lme) {
  const std::array<double, 3>& s = *scene.initial_effective_stress;
  if (const auto* dp = std::get_if<DruckerPrager>(&material)) {
    const double yield = dp->yield(s, dp->c0);
    if (yield > 1e-12 * (std::abs(s[0]) + std::abs(s[1]) + std::abs(s[2]) + dp->c0)) {
      std::ostringstream m;
      m << scene.file << ": initial.effective_stress: [" << s[0] << ", " << s[1] << ", " << s[2]
        << "] lies outside the yield surface of soil.cohesion " << dp->c0 << " Pa (yield function "
        << yield << " Pa > 0); allowed a stress on or inside the Drucker-Prager cone";
      throw SceneError(m.str());
    }
  }
  const SymTensor b = elastic_b_for_stress(material, {s[0], s[1], s[2], 0.0});
  p.be_xx.assign(p.count, b.xx);
  p.be_yy.assign(p.count, b.yy);
  p.be_zz.assign(p.count, b.zz);
  p.be_xy.assign(p.count, b.xy);
  reset_metric(p, lme);
}

}  // namespace

Model build_model(const Scene& scene, const Discretisation& mesh) {
  Model m;
  const std::size_t nn = mesh.node_x.size(), np = mesh.point_x.size();

  m.state.nodes.resize(nn);
  for (int d = 0; d < 4; ++d) {
    m.boundaries.constraint[d].assign(nn, Constraint::free);
    m.boundaries.prescribed_index[d].assign(nn, -1);
  }
  m.state.nodes.x = m.state.nodes.x0 = mesh.node_x;
  m.state.nodes.y = m.state.nodes.y0 = mesh.node_y;

  Points& p = m.state.points;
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

  m.settings.lme.gamma = scene.lme.gamma;
  m.settings.lme.tolerance = scene.lme.tolerance;
  m.settings.lme.spacing = mesh.spacing;
  m.settings.lme.metric = scene.lme.metric;
  m.settings.lme.max_size_ratio = scene.lme.max_size_ratio;
  m.settings.lme.reuse_tolerance = scene.lme.reuse;
  m.settings.consistent_integration =
      scene.solver.integration == SolverSpec::Integration::consistent;
  if (m.settings.consistent_integration)
    m.boundaries.boundary_edges = boundary_edges(mesh.triangles);
  reset_metric(p, m.settings.lme);
  const double radius = m.settings.lme.support_radius();
  m.state.search = NeighbourSearch(scene.lme.search == LmeSpec::Search::kd_tree
                                       ? NeighbourSearch::Method::kd_tree
                                       : NeighbourSearch::Method::cell_list,
                                   radius, scene.lme.skin * radius);

  m.settings.material = make_material(scene.soil);
  m.settings.dry = !scene.has_water;
  m.settings.water_density = water_density;
  if (const auto* dp = std::get_if<DruckerPrager>(&m.settings.material))
    p.cohesion.assign(np, dp->c0);
  // With an OCR and the geostatic stage, p'_c is set point by point there (0 until then).
  if (scene.soil.model == SoilSpec::Model::modified_cam_clay)
    p.preconsolidation.assign(np, scene.soil.preconsolidation_pressure);
  if (scene.initial_effective_stress)
    apply_initial_effective_stress(p, m.settings.material, scene, m.settings.lme);
  m.settings.solid_density = scene.soil.solid_density;
  m.settings.water_bulk_modulus = scene.water.bulk_modulus;
  m.settings.grain_bulk_modulus = scene.soil.grain_bulk_modulus;
  m.boundaries.gravity = scene.gravity;
  if (const auto& base = scene.base_acceleration)
    m.boundaries.base_acceleration = BaseAcceleration{base->amplitude, base->time_function};
  m.settings.drag_gamma = drag_gamma(scene.solver.drag);
  m.settings.nodal_pressure_smoothing =
      scene.solver.pressure_smoothing == SolverSpec::PressureSmoothing::nodal;
  m.settings.volume_smoothing = scene.solver.volume_smoothing == SolverSpec::VolumeSmoothing::nodal;
  m.settings.pressure_projection = scene.has_water && scene.solver.pressure_smoothing ==
                                                          SolverSpec::PressureSmoothing::projection;
  m.settings.fluctuation_modulus =
      scene.solver.pressure_fluctuation_modulus * scene.soil.shear_modulus;
  if (m.settings.pressure_projection) {
    m.state.pressure_parts.nodal.assign(nn, 0.0);
    m.state.pressure_parts.local.assign(np, 0.0);
  }
  m.settings.permeability_law = scene.water.permeability_law;
  m.settings.permeability0 = scene.water.permeability;
  m.settings.mass_damping = scene.solver.mass_damping;

  for (const auto& [name, bc] : scene.boundaries) {
    const BoundaryMesh& boundary = mesh.boundaries.at(name);
    for (int d = 0; d < 4; ++d) {
      const ComponentBC& c = bc.dof[d];
      if (c.kind == ComponentBC::Kind::free) continue;
      int index = -1;  // fixed
      if (c.kind == ComponentBC::Kind::velocity) {
        index = static_cast<int>(m.boundaries.prescribed_velocities.size());
        static const char* kDofs[] = {"u_x", "u_y", "w_x", "w_y"};
        m.boundaries.prescribed_velocities.push_back(
            {c.velocity, c.time_function, "boundaries." + name + "." + kDofs[d]});
      }
      for (int a : boundary.nodes) {
        // Where boundaries meet, a fixed component wins over a prescribed velocity.
        const bool already_fixed = m.boundaries.constraint[d][a] == Constraint::prescribed &&
                                   m.boundaries.prescribed_index[d][a] == -1;
        m.boundaries.constraint[d][a] = Constraint::prescribed;
        if (!already_fixed) m.boundaries.prescribed_index[d][a] = index;
      }
    }
    if (bc.pore_pressure && *bc.pore_pressure != 0.0) {
      m.boundaries.pore_pressure_boundaries.push_back({boundary.segments, *bc.pore_pressure});
    }
    if (bc.absorbing) {
      // Impedances of the initial mixture; undrained P speed, as the low-permeability
      // mixture moves as one medium at seismic frequencies (input/README.md "boundaries").
      // A dry scene: the dry density and no fluid stiffness.
      const double rho =
          mixture_density(scene.soil.porosity, water_density, scene.soil.solid_density);
      const double Q = scene.has_water
                           ? storage_modulus(scene.soil.porosity, scene.water.bulk_modulus,
                                             scene.soil.grain_bulk_modulus)
                           : 0.0;
      const double D = scene.soil.lame_lambda + 2.0 * scene.soil.shear_modulus;
      m.boundaries.absorbing_boundaries.push_back(
          {boundary.segments, std::sqrt(rho * (D + Q)), std::sqrt(rho * scene.soil.shear_modulus)});
    }
  }
  // Tied pairs: a node is tied once; a prescribed component of one node is imposed on its
  // partner too (a fixed one wins over a prescribed velocity, else the first node's).
  std::vector<char> tied(nn, 0);
  for (std::size_t i = 0; i < scene.tied.size(); ++i) {
    for (const auto& pair : tie_by_elevation(scene, mesh, i)) {
      for (const int a : pair) {
        if (tied[a])
          throw SceneError(scene.file + ": tied." + std::to_string(i) + ": node at (" +
                           std::to_string(mesh.node_x[a]) + ", " + std::to_string(mesh.node_y[a]) +
                           ") is already tied; allowed each node in one pair");
        tied[a] = 1;
      }
      for (int d = 0; d < 4; ++d) {
        auto& c = m.boundaries.constraint[d];
        auto& index = m.boundaries.prescribed_index[d];
        const auto [a, b] = pair;
        if (c[a] != Constraint::prescribed && c[b] != Constraint::prescribed) continue;
        const bool fixed = (c[a] == Constraint::prescribed && index[a] == -1) ||
                           (c[b] == Constraint::prescribed && index[b] == -1);
        const int shared = fixed ? -1 : c[a] == Constraint::prescribed ? index[a] : index[b];
        c[a] = c[b] = Constraint::prescribed;
        index[a] = index[b] = shared;
      }
      m.boundaries.tied_pairs.push_back(pair);
    }
  }
  for (const LoadSpec& load : scene.loads) {
    m.boundaries.loads.push_back(
        {mesh.boundaries.at(load.boundary).segments, load.traction, load.time_function});
  }

  m.scratch.resize(np, nn, m.settings.nodal_pressure_smoothing, m.settings.pressure_projection,
                   m.settings.volume_smoothing);
  m.caches.resize(np);
  return m;
}

}  // namespace otm
