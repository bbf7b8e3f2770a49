#include "app/geostatic.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "physics/mixture.hpp"
#include "schemes/explicit/explicit_step.hpp"
#include "schemes/implicit/static_gravity.hpp"
#include "step/critical_dt.hpp"
#include "step/phases.hpp"

namespace otm {

namespace {

constexpr int kPowerIterations = 60;
constexpr int kUpdatePowerIterations = 10;

double max_node_speed(const Nodes& n) {
  double largest = 0.0;
  for (std::size_t a = 0; a < n.count; ++a)
    largest = std::max(largest, std::hypot(n.vx[a], n.vy[a]));
  return largest;
}

double gravity_magnitude(const Scene& scene) {
  return -scene.gravity[1];
}

// Runs `body` on a model of the settling stage's own boundaries and settings: fluid off (w
// held), loads, base shaking and prescribed velocities off (those components held fixed), pore
// pressure held, gravity only, mass damping on. The model's state, caches and scratch move
// into the stage and back, also when `body` throws.
template <class Body>
void in_settling_stage(Model& m, const GeostaticSpec& spec, Body body) {
  const Nodes& n = m.state.nodes;
  Boundaries boundaries = m.boundaries;
  for (int d = 0; d < 4; ++d) {
    for (std::size_t a = 0; a < n.count; ++a) {
      if (d >= kWx) boundaries.constraint[d][a] = Constraint::prescribed;
      boundaries.prescribed_index[d][a] = -1;
    }
  }
  boundaries.loads.clear();
  boundaries.base_acceleration.reset();
  Settings settings = m.settings;
  settings.mass_damping = spec.settling_damping;
  settings.hold_pore_pressure = true;
  Model stage{std::move(m.state), std::move(boundaries), std::move(settings), std::move(m.caches),
              std::move(m.scratch)};
  struct Restore {
    Model& owner;
    Model& stage;
    ~Restore() {
      owner.state = std::move(stage.state);
      owner.caches = std::move(stage.caches);
      owner.scratch = std::move(stage.scratch);
    }
  } restore{m, stage};
  body(stage);
}

}  // namespace

double geostatic_K0(const Scene& scene) {
  if (scene.geostatic && scene.geostatic->K0) return *scene.geostatic->K0;
  if (scene.soil.model == SoilSpec::Model::drucker_prager)
    return 1.0 - std::sin(scene.soil.friction_angle);
  if (scene.soil.model == SoilSpec::Model::modified_cam_clay)
    return ModifiedCamClay::default_K0(scene.soil.critical_state_ratio);
  const double lambda = scene.soil.lame_lambda, G = scene.soil.shear_modulus;
  const double nu = lambda / (2.0 * (lambda + G));
  return nu / (1.0 - nu);
}

void set_hydrostatic_pore_pressure(Model& m, double water_table) {
  Points& p = m.state.points;
  const double g = std::hypot(m.boundaries.gravity[0], m.boundaries.gravity[1]);
  for (std::size_t i = 0; i < p.count; ++i) {
    p.pore_pressure[i] = m.settings.water_density * g * std::max(0.0, water_table - p.y[i]);
    p.pore_pressure0[i] = p.pore_pressure[i];
  }
}

double TopSurface::top_at(double x) const {
  double top = -std::numeric_limits<double>::infinity();
  for (const auto& s : segments) {
    const double xa = s[0], ya = s[1], xb = s[2], yb = s[3];
    if (x < std::min(xa, xb) || x > std::max(xa, xb)) continue;
    top = std::max(top, ya + (yb - ya) * (x - xa) / (xb - xa));
  }
  if (std::isfinite(top)) return top;
  for (std::size_t a = 0; a < node_x.size(); ++a)
    if (std::abs(node_x[a] - x) <= spacing) top = std::max(top, node_y[a]);
  return top;
}

TopSurface top_surface(const Discretisation& mesh) {
  TopSurface surface;
  surface.node_x = mesh.node_x;
  surface.node_y = mesh.node_y;
  surface.spacing = mesh.spacing;
  for (const auto& [name, boundary] : mesh.boundaries) {
    for (const auto& [a, b] : boundary.segments) {
      // Body on the left of a -> b: the outward normal (dy, -dx) points up where dx < 0.
      const double dx = mesh.node_x[b] - mesh.node_x[a];
      if (dx < 0.0)
        surface.segments.push_back(
            {mesh.node_x[a], mesh.node_y[a], mesh.node_x[b], mesh.node_y[b]});
    }
  }
  return surface;
}

void apply_k0_state(Model& m, const Scene& scene, const TopSurface& surface) {
  const GeostaticSpec& spec = *scene.geostatic;
  set_hydrostatic_pore_pressure(m, spec.water_table);
  const double K0 = geostatic_K0(scene), g = gravity_magnitude(scene);
  const double rho_w = m.settings.water_density;
  const SoilSpec& soil = scene.soil;
  const bool clay = soil.model == SoilSpec::Model::modified_cam_clay;
  const double pressure_floor = kCamClayPressureFloor * soil.reference_pressure;
  Points& p = m.state.points;
  for (std::size_t i = 0; i < p.count; ++i) {
    const double rho = mixture_density(p.porosity[i], rho_w, m.settings.solid_density);
    const double y = p.y[i], top = std::max(surface.top_at(p.x[i]), y);
    // The part of the column below the water table is buoyant.
    const double submerged = std::max(0.0, std::min(top, spec.water_table) - y);
    const double vertical = rho * g * (top - y) - rho_w * g * submerged;
    SymTensor tau{-K0 * vertical, -vertical, -K0 * vertical, 0.0};  // J = 1
    if (clay) {
      // Cam-Clay's elastic law needs p' > 0: at and near the surface the mean stress is raised
      // to the floor by an isotropic compression, q kept.
      const double pressure = (1.0 + 2.0 * K0) * vertical / 3.0;
      const double raise = std::max(0.0, pressure_floor - pressure);
      tau.xx -= raise;
      tau.yy -= raise;
      tau.zz -= raise;
      if (soil.overconsolidation_ratio)
        p.preconsolidation[i] =
            *soil.overconsolidation_ratio *
            ModifiedCamClay::ellipse_through(pressure + raise, std::abs(1.0 - K0) * vertical,
                                             soil.critical_state_ratio);
    }
    const SymTensor b = elastic_b_for_stress(m.settings.material, tau);
    p.be_xx[i] = b.xx;
    p.be_yy[i] = b.yy;
    p.be_zz[i] = b.zz;
    p.be_xy[i] = b.xy;
  }
  reset_metric(p, m.settings.lme);
}

GeostaticSummary settle(Model& m, const Scene& scene, bool progress) {
  const GeostaticSpec& spec = *scene.geostatic;
  GeostaticSummary summary;
  summary.K0 = geostatic_K0(scene);
  summary.water_table = spec.water_table;
  const Nodes& n = m.state.nodes;

  // Minimum settling time: two drained P-wave transits of the body height.
  double y_min = std::numeric_limits<double>::infinity(), y_max = -y_min;
  for (std::size_t a = 0; a < n.count; ++a) {
    y_min = std::min(y_min, n.y[a]);
    y_max = std::max(y_max, n.y[a]);
  }
  const double rho =
      mixture_density(scene.soil.porosity, m.settings.water_density, m.settings.solid_density);
  const double drained_speed =
      std::sqrt((scene.soil.lame_lambda + 2.0 * scene.soil.shear_modulus) / rho);
  summary.min_time = spec.min_time ? *spec.min_time
                                   : std::min(spec.max_time, 2.0 * (y_max - y_min) / drained_speed);

  const double wall_start = omp_get_wtime();
  in_settling_stage(m, spec, [&](Model& stage) {
    const Nodes& settling_nodes = stage.state.nodes;
    initialise(stage);
    CriticalTimeStep critical;
    critical.estimate(stage, kPowerIterations);
    // The stage is explicit. time.dt fixes its step only in an explicit run: in an implicit
    // one it is Newton's step, many explicit critical steps long.
    const bool fixed_dt = scene.time.dt && scene.solver.scheme == SolverSpec::Scheme::explicit_;
    auto choose_dt = [&] { return fixed_dt ? *scene.time.dt : scene.time.cfl * critical.last(); };
    double dt = choose_dt();
    PhaseSeconds seconds{};
    const State& state = stage.state;
    bool finite = accelerations(stage, state.time, dt);
    while (finite && state.time < spec.max_time * (1.0 - 1e-12)) {
      if (state.step > 0 && state.step % scene.time.critical_dt_every == 0) {
        critical.estimate(stage, kUpdatePowerIterations);
        dt = choose_dt();
      }
      finite = explicit_step(stage, std::min(dt, spec.max_time - state.time), seconds);
      summary.max_velocity = max_node_speed(settling_nodes);
      if (!std::isfinite(summary.max_velocity)) finite = false;
      if (state.time >= summary.min_time && summary.max_velocity < spec.velocity_tolerance) {
        summary.converged = true;
        break;
      }
    }
    summary.finite = finite;
    summary.settling_steps = state.step;
    summary.settling_time = state.time;
    summary.dt = dt;
  });
  summary.wall_seconds = omp_get_wtime() - wall_start;
  if (progress) {
    std::fprintf(stderr,
                 "otmsoil: geostatic settling %s after %ld steps, t = %.4g s (minimum %.4g s), "
                 "max |v| = %.3e m/s (tolerance %.1e)\n",
                 summary.converged ? "converged" : "NOT converged", summary.settling_steps,
                 summary.settling_time, summary.min_time, summary.max_velocity,
                 spec.velocity_tolerance);
  }
  return summary;
}

GeostaticSummary settle_static(Model& m, const Scene& scene, bool progress) {
  const GeostaticSpec& spec = *scene.geostatic;
  GeostaticSummary summary;
  summary.method = GeostaticSpec::Settling::static_;
  summary.K0 = geostatic_K0(scene);
  summary.water_table = spec.water_table;
  StaticGravitySettings settings;
  settings.load_steps = spec.load_steps;
  settings.newton.residual_tolerance = scene.solver.newton_tolerance;
  settings.newton.increment_tolerance = scene.solver.newton_increment_tolerance;
  settings.newton.max_iterations = scene.solver.newton_max_iterations;
  settings.progress = progress;
  const double wall_start = omp_get_wtime();
  in_settling_stage(m, spec, [&](Model& stage) {
    initialise(stage);
    const StaticGravityReport r = solve_static_gravity(stage, settings);
    summary.load_steps = r.load_steps;
    summary.load_step_retries = r.retries;
    summary.equilibrium_passes = r.equilibrium_passes;
    summary.newton_iterations = r.newton_iterations;
    summary.equilibrium_residual = r.residual;
    summary.settling_steps = r.load_steps + r.equilibrium_passes;
  });
  summary.wall_seconds = omp_get_wtime() - wall_start;
  summary.converged = true;
  if (progress) {
    std::fprintf(stderr,
                 "otmsoil: geostatic static gravity solve converged: %d load steps (%d retried), "
                 "%d equilibrium passes, %ld Newton iterations, |R| / |W| = %.3e, %.3g s\n",
                 summary.load_steps, summary.load_step_retries, summary.equilibrium_passes,
                 summary.newton_iterations, summary.equilibrium_residual, summary.wall_seconds);
  }
  return summary;
}

void reset_to_settled(Model& m, const Scene& scene) {
  Nodes& n = m.state.nodes;
  n.x0 = n.x;
  n.y0 = n.y;
  for (Array* a : {&n.ux, &n.uy, &n.wx, &n.wy, &n.vx, &n.vy, &n.wvx, &n.wvy, &n.ax, &n.ay, &n.wax,
                   &n.way, &n.dux, &n.duy, &n.dwx, &n.dwy}) {
    std::fill(a->begin(), a->end(), 0.0);
  }
  for (Array& f : m.scratch.damping_force) std::fill(f.begin(), f.end(), 0.0);
  for (Array& f : m.scratch.drag_force) std::fill(f.begin(), f.end(), 0.0);

  Points& p = m.state.points;
  p.x0 = p.x;
  p.y0 = p.y;
  p.volume0 = p.volume;
  p.porosity0 = p.porosity;
  for (std::size_t i = 0; i < p.count; ++i) {
    // Keep sigma': with J = 1 from now on, tau must equal the settled Cauchy stress.
    const SymTensor b =
        elastic_b_for_stress(m.settings.material, {p.sxx[i], p.syy[i], p.szz[i], p.sxy[i]});
    p.be_xx[i] = b.xx;
    p.be_yy[i] = b.yy;
    p.be_zz[i] = b.zz;
    p.be_xy[i] = b.xy;
    p.Fxx[i] = p.Fyy[i] = p.J[i] = 1.0;
    p.Fxy[i] = p.Fyx[i] = 0.0;
    p.dFxx[i] = p.dFyy[i] = 1.0;
    p.dFxy[i] = p.dFyx[i] = 0.0;
    p.div_w[i] = 0.0;
  }
  reset_metric(p, m.settings.lme);
  for (Array* a : {&m.state.pressure_parts.nodal, &m.state.pressure_parts.local})
    std::fill(a->begin(), a->end(), 0.0);
  std::fill(m.scratch.plastic_dissipation.begin(), m.scratch.plastic_dissipation.end(), 0.0);
  set_hydrostatic_pore_pressure(m, scene.geostatic->water_table);
  m.state.time = 0.0;
  m.state.step = 0;
}

GeostaticSummary run_geostatic_stage(Model& m, const Scene& scene, const Discretisation& mesh,
                                     bool progress) {
  apply_k0_state(m, scene, top_surface(mesh));
  if (progress) {
    std::fprintf(stderr,
                 "otmsoil: geostatic stage: water table y = %g m, K0 = %.4g, K0 stress and "
                 "hydrostatic p0 at %zu points\n",
                 scene.geostatic->water_table, geostatic_K0(scene), m.state.points.count);
  }
  GeostaticSummary summary = scene.geostatic->method == GeostaticSpec::Settling::static_
                                 ? settle_static(m, scene, progress)
                                 : settle(m, scene, progress);
  if (summary.converged) reset_to_settled(m, scene);
  return summary;
}

}  // namespace otm
