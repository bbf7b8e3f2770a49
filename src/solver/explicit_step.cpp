#include "solver/explicit_step.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

#include "core/integration_correction.hpp"
#include "physics/materials/elastic_state.hpp"
#include "physics/mixture.hpp"
#include "physics/permeability.hpp"
#include "solver/boundary_forces.hpp"

namespace otm {

void predict(Nodes& nodes, const Boundaries& boundaries, double t, double dt, int dof_count) {
  const DofArrays a = dof_arrays(nodes);
  const long nn = static_cast<long>(nodes.count);
  for (int d = 0; d < dof_count; ++d) {
    Array &disp = *a.disp[d], &inc = *a.inc[d], &vel = *a.vel[d], &acc = *a.acc[d];
    const auto& constraint = boundaries.constraint[d];
#pragma omp parallel for schedule(static)
    for (long i = 0; i < nn; ++i) {
      if (constraint[i] == Constraint::prescribed) {
        const int k = boundaries.prescribed_index[d][i];
        const double v0 = k < 0 ? 0.0 : boundaries.prescribed_velocities[k].at(t);
        const double v1 = k < 0 ? 0.0 : boundaries.prescribed_velocities[k].at(t + dt);
        inc[i] = 0.5 * dt * (v0 + v1);
        acc[i] = (v1 - v0) / dt;
        vel[i] = v1;
      } else {
        inc[i] = dt * vel[i] + 0.5 * dt * dt * acc[i];
        vel[i] += 0.5 * dt * acc[i];
      }
      disp[i] += inc[i];
    }
  }
}

void move(Nodes& nodes, Points& points, const ShapeTable& shape) {
  const long np = static_cast<long>(points.count), nn = static_cast<long>(nodes.count);
  const Array &dux = nodes.dux, &duy = nodes.duy;
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    double dx = 0.0, dy = 0.0;
    for (int e = shape.offset[p]; e < shape.offset[p + 1]; ++e) {
      const int a = shape.node[e];
      dx += shape.N[e] * dux[a];
      dy += shape.N[e] * duy[a];
    }
    points.x[p] += dx;
    points.y[p] += dy;
  }
#pragma omp parallel for schedule(static)
  for (long a = 0; a < nn; ++a) {
    nodes.x[a] += dux[a];
    nodes.y[a] += duy[a];
  }
}

void deform(Points& points, const Nodes& nodes, const ShapeTable& shape, Array& delta_ln_J,
            Array& delta_div_w, bool with_water, LmeMetric metric) {
  const bool push_metric = metric != LmeMetric::isotropic;
  const long np = static_cast<long>(points.count);
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    const PointGradient g = with_water
                                ? point_gradient(shape, p, nodes.dux.data(), nodes.duy.data(),
                                                 nodes.dwx.data(), nodes.dwy.data())
                                : point_gradient_u(shape, p, nodes.dux.data(), nodes.duy.data());
    // Delta F = I + grad(du) (seed step 3; reference §6.2), F <- Delta F F.
    const double fxx = 1.0 + g.xx, fxy = g.xy, fyx = g.yx, fyy = 1.0 + g.yy;
    const double Fxx = fxx * points.Fxx[p] + fxy * points.Fyx[p];
    const double Fxy = fxx * points.Fxy[p] + fxy * points.Fyy[p];
    const double Fyx = fyx * points.Fxx[p] + fyy * points.Fyx[p];
    const double Fyy = fyx * points.Fxy[p] + fyy * points.Fyy[p];
    points.Fxx[p] = Fxx;
    points.Fxy[p] = Fxy;
    points.Fyx[p] = Fyx;
    points.Fyy[p] = Fyy;
    // The step's incremental gradient for phase 7 (composed, in case phase 7 has not run).
    const double dxx = points.dFxx[p], dxy = points.dFxy[p], dyx = points.dFyx[p],
                 dyy = points.dFyy[p];
    points.dFxx[p] = fxx * dxx + fxy * dyx;
    points.dFxy[p] = fxx * dxy + fxy * dyy;
    points.dFyx[p] = fyx * dxx + fyy * dyx;
    points.dFyy[p] = fyx * dxy + fyy * dyy;
    const double J = Fxx * Fyy - Fxy * Fyx;
    delta_ln_J[p] = std::log(J / points.J[p]);
    if (with_water) delta_div_w[p] = g.div_w;
    points.J[p] = J;
    points.volume[p] = J * points.volume0[p];
    points.porosity[p] = porosity_from_J(points.porosity0[p], J);  // solid mass balance
    if (push_metric) {
      // B <- dF^-T B dF^-1 (reference §6.5), and the multiplier with it, lambda <- dF^-T lambda,
      // which keeps the exponent lambda . d_a and so warm-starts exactly under an affine step.
      const Metric b = push_forward({points.metric_xx[p], points.metric_xy[p], points.metric_yy[p]},
                                    fxx, fxy, fyx, fyy);
      points.metric_xx[p] = b.xx;
      points.metric_xy[p] = b.xy;
      points.metric_yy[p] = b.yy;
      const double inv_det = 1.0 / (fxx * fyy - fxy * fyx);
      const double lx = points.lambda_x[p], ly = points.lambda_y[p];
      points.lambda_x[p] = (fyy * lx - fyx * ly) * inv_det;
      points.lambda_y[p] = (fxx * ly - fxy * lx) * inv_det;
    }
  }
}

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
  // Nodal projection dp_a = sum N dp V / sum N V, gathered over the transpose in point order.
#pragma omp parallel for schedule(static)
  for (long a = 0; a < nn; ++a) {
    double weighted = 0.0, weight = 0.0;
    for (int k = s.node_offset[a]; k < s.node_offset[a + 1]; ++k) {
      const int e = s.node_entry[k], i = s.node_entry_point[k];
      weighted += s.N[e] * scratch.pressure_increment_V[i];
      weight += s.N[e] * points.volume[i];
    }
    scratch.node_pressure_increment[a] = weight > 0.0 ? weighted / weight : 0.0;
  }
  // Interpolated back with the same shape functions: dp_p = sum N_a dp_a.
#pragma omp parallel for schedule(static)
  for (long p = 0; p < np; ++p) {
    double dp = 0.0;
    for (int e = s.offset[p]; e < s.offset[p + 1]; ++e) {
      dp += s.N[e] * scratch.node_pressure_increment[s.node[e]];
    }
    points.pore_pressure[p] += dp;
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

void reconnect(State& state, const Settings& settings, const Boundaries& boundaries) {
  compute_shape_table(state.points, state.nodes, state.search, settings.lme, state.shape);
  if (settings.consistent_integration) {
    integration_correction(state.shape, state.points.volume, state.nodes, boundaries.boundary_edges,
                           settings.lme.spacing, state.integration);
  }
  if (!state.shape.extended_points.empty()) {
    state.lme_extended_point_steps += static_cast<long>(state.shape.extended_points.size());
    if (state.lme_first_extended_step < 0) state.lme_first_extended_step = state.step;
  }
}

namespace {

// Dry single-phase run: the point mass is the dry mass (1 - n) rho_s V, and only the nodal mass
// is lumped.
void lump_dry_masses(State& state, const Settings& settings, Scratch& scratch) {
  Points& p = state.points;
  const long np = static_cast<long>(p.count), nn = static_cast<long>(state.nodes.count);
  const double rho_s = settings.solid_density;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < np; ++i) {
    p.density[i] = (1.0 - p.porosity[i]) * rho_s;
    scratch.point_mass[i] = p.density[i] * p.volume[i];
  }
  const ShapeTable& s = state.shape;
  Nodes& nodes = state.nodes;
#pragma omp parallel for schedule(static)
  for (long a = 0; a < nn; ++a) {
    double mass = 0.0;
    for (int k = s.node_offset[a]; k < s.node_offset[a + 1]; ++k) {
      mass += s.N[s.node_entry[k]] * scratch.point_mass[s.node_entry_point[k]];
    }
    nodes.mass_mixture[a] = mass;
  }
}

}  // namespace

void lump_masses(State& state, const Settings& settings, Scratch& scratch) {
  if (settings.dry) {
    lump_dry_masses(state, settings, scratch);
    return;
  }
  Points& p = state.points;
  const long np = static_cast<long>(p.count), nn = static_cast<long>(state.nodes.count);
  const double rho_w = settings.water_density, rho_s = settings.solid_density;
#pragma omp parallel for schedule(static)
  for (long i = 0; i < np; ++i) {
    const double n = p.porosity[i], V = p.volume[i];
    p.density[i] = mixture_density(n, rho_w, rho_s);
    scratch.point_mass[i] = p.density[i] * V;
    scratch.point_water_mass[i] = rho_w * V;
    scratch.point_water_mass_over_n[i] = rho_w / n * V;
    scratch.point_drag[i] = drag_coefficient(rho_w, p.permeability[i]) * V;
  }
  const ShapeTable& s = state.shape;
  Nodes& nodes = state.nodes;
#pragma omp parallel for schedule(static)
  for (long a = 0; a < nn; ++a) {
    double mass = 0.0, water = 0.0, water_over_n = 0.0, drag = 0.0;
    for (int k = s.node_offset[a]; k < s.node_offset[a + 1]; ++k) {
      const int e = s.node_entry[k], i = s.node_entry_point[k];
      const double N = s.N[e];
      mass += N * scratch.point_mass[i];
      water += N * scratch.point_water_mass[i];
      water_over_n += N * scratch.point_water_mass_over_n[i];
      drag += N * scratch.point_drag[i];
    }
    nodes.mass_mixture[a] = mass;
    nodes.mass_water[a] = water;
    nodes.mass_water_over_n[a] = water_over_n;
    nodes.drag[a] = drag;
  }
}

namespace {

// Kirchhoff stress of point i: of F for the total model; for the state-based models the point
// state advances by the step's incremental gradient, which is then consumed (reset to I), and
// the plastic dissipation V0 tau : delta eps^p of the step is recorded.
SymTensor point_kirchhoff_stress(Points& p, const Material& material, Scratch& scratch, long i) {
  if (!is_state_based(material))
    return kirchhoff_stress(material, Tensor2{p.Fxx[i], p.Fxy[i], p.Fyx[i], p.Fyy[i]});
  const Tensor2 f{p.dFxx[i], p.dFxy[i], p.dFyx[i], p.dFyy[i]};
  PlasticState state{
      {p.be_xx[i], p.be_yy[i], p.be_zz[i], p.be_xy[i]}, p.cohesion[i], p.plastic_strain[i]};
  const SymTensor previous_b = state.elastic_b;
  ReturnMode mode = ReturnMode::elastic;
  const SymTensor tau = advance_state(material, f, state, &mode);
  p.be_xx[i] = state.elastic_b.xx;
  p.be_yy[i] = state.elastic_b.yy;
  p.be_zz[i] = state.elastic_b.zz;
  p.be_xy[i] = state.elastic_b.xy;
  p.cohesion[i] = state.cohesion;
  p.plastic_strain[i] = state.plastic_strain;
  p.return_mode[i] = static_cast<std::int8_t>(mode);
  p.dFxx[i] = p.dFyy[i] = 1.0;
  p.dFxy[i] = p.dFyx[i] = 0.0;
  double dissipation = 0.0;
  if (mode != ReturnMode::elastic) {
    // delta eps^p = eps_tr - eps^e_{k+1} (coaxial, reference §7.1 step 7).
    // The trial state is recomputed only for the (few) plastic points of the step.
    const SymTensor trial_b = push_forward_elastic_b(f, previous_b);
    const SymTensor e_tr = log_strain_of_b(trial_b), e = log_strain_of_b(state.elastic_b);
    const SymTensor plastic{e_tr.xx - e.xx, e_tr.yy - e.yy, e_tr.zz - e.zz, e_tr.xy - e.xy};
    dissipation = p.volume0[i] * double_contraction(tau, plastic);
  }
  scratch.plastic_dissipation[i] = dissipation;
  return tau;
}

// V (sigma' - p I) and V p of point i for the gather of phase 8.
void store_stress_resultants(const Points& p, long i, bool with_water, Scratch& scratch) {
  const double V = p.volume[i], pw = p.pore_pressure[i];
  scratch.total_stress_xx_V[i] = V * (p.sxx[i] - pw);
  scratch.total_stress_yy_V[i] = V * (p.syy[i] - pw);
  scratch.total_stress_xy_V[i] = V * p.sxy[i];
  if (with_water) scratch.pore_pressure_V[i] = V * pw;
}

}  // namespace

void effective_stress(Points& p, const Settings& settings, Scratch& scratch) {
  const long np = static_cast<long>(p.count);
  const bool with_water = !settings.dry;
  // The elastic metric follows b^e (lme_metric.hpp); for the total-F models b^e = F F^T, which
  // the push-forward of phase 3 already gives.
  const bool elastic_metric =
      settings.lme.metric == LmeMetric::elastic && is_state_based(settings.material);
  const double beta = settings.lme.beta();
#pragma omp parallel for schedule(static)
  for (long i = 0; i < np; ++i) {
    const SymTensor tau = point_kirchhoff_stress(p, settings.material, scratch, i);
    if (elastic_metric) {
      const Metric b = bounded_size(
          metric_of_stretch(beta, p.be_xx[i], p.be_xy[i], p.be_yy[i], p.reference_stretch_xx[i],
                            p.reference_stretch_xy[i], p.reference_stretch_yy[i]),
          beta, p.J[i], settings.lme.max_size_ratio);
      p.metric_xx[i] = b.xx;
      p.metric_xy[i] = b.xy;
      p.metric_yy[i] = b.yy;
    }
    const double inv_J = 1.0 / p.J[i];
    p.sxx[i] = tau.xx * inv_J;
    p.syy[i] = tau.yy * inv_J;
    p.szz[i] = tau.zz * inv_J;
    p.sxy[i] = tau.xy * inv_J;
    store_stress_resultants(p, i, with_water, scratch);
  }
}

void stress_resultants(const Points& points, bool with_water, Scratch& scratch) {
  const long np = static_cast<long>(points.count);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < np; ++i) store_stress_resultants(points, i, with_water, scratch);
}

void boundary_forces(Nodes& n, const Boundaries& boundaries, double t) {
  for (const TractionLoad& load : boundaries.loads) {
    const double scale = load.time_function(t);
    const double tx = load.traction[0] * scale, ty = load.traction[1] * scale;
    for (const auto& [a, b] : load.segments) {
      const double length = std::hypot(n.x[b] - n.x[a], n.y[b] - n.y[a]);
      for (int node : {a, b}) {
        n.force[kUx][node] += 0.5 * length * tx;
        n.force[kUy][node] += 0.5 * length * ty;
        n.external_force[kUx][node] += 0.5 * length * tx;
        n.external_force[kUy][node] += 0.5 * length * ty;
      }
    }
  }
  // -integral of p N n ds on a drained boundary (reference §6.4), fluid equation only.
  for (const PorePressureBoundary& bc : boundaries.pore_pressure_boundaries) {
    for (const auto& [a, b] : bc.segments) {
      // The outward normal times the segment length is (dy, -dx).
      const double dx = n.x[b] - n.x[a], dy = n.y[b] - n.y[a];
      for (int node : {a, b}) {
        n.force[kWx][node] -= 0.5 * bc.pore_pressure * dy;
        n.force[kWy][node] += 0.5 * bc.pore_pressure * dx;
        n.external_force[kWx][node] -= 0.5 * bc.pore_pressure * dy;
        n.external_force[kWy][node] += 0.5 * bc.pore_pressure * dx;
      }
    }
  }
}

void dashpot_forces(Nodes& n, const Boundaries& boundaries, Scratch& scratch) {
  if (boundaries.absorbing_boundaries.empty()) return;
  std::fill(scratch.dashpot_force[0].begin(), scratch.dashpot_force[0].end(), 0.0);
  std::fill(scratch.dashpot_force[1].begin(), scratch.dashpot_force[1].end(), 0.0);
  for (const AbsorbingBoundary& bc : boundaries.absorbing_boundaries) {
    for (const auto& [a, b] : bc.segments) {
      const double dx = n.x[b] - n.x[a], dy = n.y[b] - n.y[a];
      const double length = std::hypot(dx, dy);
      const double tx = dx / length, ty = dy / length;  // tangent; outward normal (ty, -tx)
      for (int node : {a, b}) {
        const double vn = n.vx[node] * ty - n.vy[node] * tx;
        const double vt = n.vx[node] * tx + n.vy[node] * ty;
        const double fn = -0.5 * length * bc.normal_impedance * vn;
        const double ft = -0.5 * length * bc.shear_impedance * vt;
        const double fx = fn * ty + ft * tx, fy = -fn * tx + ft * ty;
        scratch.dashpot_force[0][node] += fx;
        scratch.dashpot_force[1][node] += fy;
        n.force[kUx][node] += fx;
        n.force[kUy][node] += fy;
      }
    }
  }
}

namespace {

struct RowSolution {
  double au, aw;
};

// One direction of the 2x2 system [m, m_w; m_w, m_ww] [a_u; a_w] = [f_u; f_w]; a prescribed
// component keeps its value (au, aw in) and moves to the right-hand side (reference §6.4).
RowSolution solve_rows(double mass, double mw, double mww, double fu, double fw, bool u_prescribed,
                       bool w_prescribed, double au, double aw) {
  if (mass <= 0.0) return {u_prescribed ? au : 0.0, w_prescribed ? aw : 0.0};
  if (mww <= 0.0) return {u_prescribed ? au : fu / mass, 0.0};  // dry: no w row
  if (!u_prescribed && !w_prescribed) {
    const double det = mass * mww - mw * mw;
    return {(mww * fu - mw * fw) / det, (mass * fw - mw * fu) / det};
  }
  if (!u_prescribed) return {(fu - mw * aw) / mass, aw};
  if (!w_prescribed) return {au, (fw - mw * au) / mww};
  return {au, aw};
}

// Tied pairs (scene "tied"): the 2x2 system of the pair's summed masses and forces, solved
// once; both nodes get its accelerations, and their own drag force and reactions. Prescribed
// components are shared by both nodes of a pair (build_model), so only the free ones change.
void tied_accelerations(Nodes& n, const Settings& settings, const Boundaries& boundaries,
                        Scratch& scratch, double dt) {
  const long pairs = static_cast<long>(boundaries.tied_pairs.size());
  const double gamma_drag = settings.drag_gamma;
#pragma omp parallel for schedule(static)
  for (long k = 0; k < pairs; ++k) {
    const auto [a, b] = boundaries.tied_pairs[k];
    for (int dir = 0; dir < 2; ++dir) {
      const int du = dir, dw = dir + 2;
      Array& acc_u = dir == 0 ? n.ax : n.ay;
      Array& acc_w = dir == 0 ? n.wax : n.way;
      const Array& wdot = dir == 0 ? n.wvx : n.wvy;
      const bool u_prescribed = boundaries.prescribed(du, a);
      const bool w_prescribed = boundaries.prescribed(dw, a);
      if (u_prescribed && w_prescribed) continue;
      const double mass = n.mass_mixture[a] + n.mass_mixture[b];
      const double mw = n.mass_water[a] + n.mass_water[b];
      const double c = n.drag[a] + n.drag[b];
      const double mww = n.mass_water_over_n[a] + n.mass_water_over_n[b] + gamma_drag * dt * c;
      const double fu = n.force[du][a] + n.force[du][b];
      const double fw = n.force[dw][a] - n.drag[a] * wdot[a] + n.force[dw][b] - n.drag[b] * wdot[b];
      const auto [au, aw] =
          solve_rows(mass, mw, mww, fu, fw, u_prescribed, w_prescribed, acc_u[a], acc_w[a]);
      for (const int node : {a, b}) {
        acc_u[node] = au;
        acc_w[node] = aw;
        const double drag_velocity = w_prescribed ? wdot[node] : wdot[node] + gamma_drag * dt * aw;
        scratch.drag_force[dir][node] = n.drag[node] * drag_velocity;
        n.reaction[du][node] =
            u_prescribed ? n.mass_mixture[node] * au + n.mass_water[node] * aw - n.force[du][node]
                         : 0.0;
        n.reaction[dw][node] = w_prescribed
                                   ? n.mass_water[node] * au + n.mass_water_over_n[node] * aw +
                                         n.drag[node] * wdot[node] - n.force[dw][node]
                                   : 0.0;
      }
    }
  }
}

}  // namespace

namespace {

// Phase 8. WithWater = false (dry single-phase runs) keeps the u rows alone: f_u = external -
// integral sigma' grad N and a_u = f_u / m per node and direction (solve_rows with m_w = 0 and
// no w row).
template <bool WithWater>
bool accelerations_of(State& state, const Settings& settings, const Boundaries& boundaries,
                      Scratch& scratch, double t, double dt) {
  Nodes& n = state.nodes;
  const ShapeTable& s = state.shape;
  const long nn = static_cast<long>(n.count);
  const double base = base_acceleration_at(boundaries, t);
  const double gx = boundaries.gravity[0] - base, gy = boundaries.gravity[1];

#pragma omp parallel for schedule(static)
  for (long a = 0; a < nn; ++a) {
    // f_u = -integral (sigma' - p I) grad N, f_w = +integral p grad N (reference §6.4).
    const double* pv = WithWater ? scratch.pore_pressure_V.data() : nullptr;
    const NodeGather g =
        settings.consistent_integration
            ? gather_of<WithWater, true>(s, a, scratch.total_stress_xx_V.data(),
                                         scratch.total_stress_yy_V.data(),
                                         scratch.total_stress_xy_V.data(), pv,
                                         state.integration.xi_x[a], state.integration.xi_y[a])
            : gather_of<WithWater>(s, a, scratch.total_stress_xx_V.data(),
                                   scratch.total_stress_yy_V.data(),
                                   scratch.total_stress_xy_V.data(), pv);
    const double body_u = n.mass_mixture[a];
    n.external_force[kUx][a] = body_u * gx;
    n.external_force[kUy][a] = body_u * gy;
    n.force[kUx][a] = body_u * gx - g.ux;
    n.force[kUy][a] = body_u * gy - g.uy;
    if constexpr (WithWater) {
      const double body_w = n.mass_water[a];
      n.external_force[kWx][a] = body_w * gx;
      n.external_force[kWy][a] = body_w * gy;
      n.force[kWx][a] = body_w * gx + g.wx;
      n.force[kWy][a] = body_w * gy + g.wy;
    }
  }
  boundary_forces(n, boundaries, t);
  if (settings.mass_damping > 0.0) {
    // Mass-proportional damping -alpha M v at the predicted velocities (both equations).
    const double alpha = settings.mass_damping;
#pragma omp parallel for schedule(static)
    for (long a = 0; a < nn; ++a) {
      const double mass = n.mass_mixture[a], vx = n.vx[a], vy = n.vy[a];
      if constexpr (WithWater) {
        const double mw = n.mass_water[a], mn = n.mass_water_over_n[a];
        const double wx = n.wvx[a], wy = n.wvy[a];
        const double f[4] = {alpha * (mass * vx + mw * wx), alpha * (mass * vy + mw * wy),
                             alpha * (mw * vx + mn * wx), alpha * (mw * vy + mn * wy)};
        for (int d = 0; d < 4; ++d) {
          scratch.damping_force[d][a] = f[d];
          n.force[d][a] -= f[d];
        }
      } else {
        const double f[2] = {alpha * mass * vx, alpha * mass * vy};
        for (int d = 0; d < 2; ++d) {
          scratch.damping_force[d][a] = f[d];
          n.force[d][a] -= f[d];
        }
      }
    }
  }
  dashpot_forces(n, boundaries, scratch);

  // Per node and direction: [m, m_w; m_w, m_n + g dt c] [a_u; a_w] = [f_u; f_w - c wdot_pred].
  const double gamma_drag = settings.drag_gamma;
  int non_finite = 0;
#pragma omp parallel for schedule(static) reduction(| : non_finite)
  for (long a = 0; a < nn; ++a) {
    const double mass = n.mass_mixture[a];
    const double mw = WithWater ? n.mass_water[a] : 0.0;
    const double mn = WithWater ? n.mass_water_over_n[a] : 0.0;
    const double c = WithWater ? n.drag[a] : 0.0;
    for (int dir = 0; dir < 2; ++dir) {
      const int du = dir, dw = dir + 2;
      Array& acc_u = dir == 0 ? n.ax : n.ay;
      const bool u_prescribed = boundaries.prescribed(du, a);
      const double fu = n.force[du][a];
      if constexpr (!WithWater) {
        // acc_u holds the prescribed value where prescribed; mww = 0: no w row.
        const double au =
            solve_rows(mass, 0.0, 0.0, fu, 0.0, u_prescribed, false, acc_u[a], 0.0).au;
        acc_u[a] = au;
        n.reaction[du][a] = u_prescribed ? mass * au - fu : 0.0;
        if (!std::isfinite(au)) non_finite |= 1;
      } else {
        Array& acc_w = dir == 0 ? n.wax : n.way;
        const double wdot_pred = dir == 0 ? n.wvx[a] : n.wvy[a];
        const double fw = n.force[dw][a] - c * wdot_pred;
        const bool w_prescribed = boundaries.prescribed(dw, a);
        const double mww = mn + gamma_drag * dt * c;
        // acc_u, acc_w hold the prescribed values where prescribed.
        const auto [au, aw] =
            solve_rows(mass, mw, mww, fu, fw, u_prescribed, w_prescribed, acc_u[a], acc_w[a]);
        acc_u[a] = au;
        acc_w[a] = aw;
        const double drag_velocity = w_prescribed ? wdot_pred : wdot_pred + gamma_drag * dt * aw;
        scratch.drag_force[dir][a] = c * drag_velocity;
        n.reaction[du][a] = u_prescribed ? mass * au + mw * aw - fu : 0.0;
        n.reaction[dw][a] = w_prescribed ? mw * au + mn * aw + c * wdot_pred - n.force[dw][a] : 0.0;
        if (!std::isfinite(au) || !std::isfinite(aw)) non_finite |= 1;
      }
    }
  }
  tied_accelerations(n, settings, boundaries, scratch, dt);
  return non_finite == 0;
}

}  // namespace

bool accelerations(State& state, const Settings& settings, const Boundaries& boundaries,
                   Scratch& scratch, double t, double dt) {
  return settings.dry ? accelerations_of<false>(state, settings, boundaries, scratch, t, dt)
                      : accelerations_of<true>(state, settings, boundaries, scratch, t, dt);
}

void correct(Nodes& nodes, const Boundaries& boundaries, double dt, int dof_count) {
  const DofArrays a = dof_arrays(nodes);
  const long nn = static_cast<long>(nodes.count);
  for (int d = 0; d < dof_count; ++d) {
    Array &vel = *a.vel[d], &acc = *a.acc[d];
    const auto& constraint = boundaries.constraint[d];
#pragma omp parallel for schedule(static)
    for (long i = 0; i < nn; ++i) {
      if (constraint[i] != Constraint::prescribed) vel[i] += 0.5 * dt * acc[i];
    }
  }
}

namespace {

template <class Run>
void timed(PhaseSeconds& seconds, Phase phase, Run&& run) {
  const double start = omp_get_wtime();
  run();
  seconds[phase] += omp_get_wtime() - start;
}

}  // namespace

void advance_configuration(State& state, const Settings& settings, const Boundaries& boundaries,
                           Scratch& scratch, PhaseSeconds& seconds) {
  auto timed = [&seconds](Phase phase, auto&& run) { otm::timed(seconds, phase, run); };
  timed(kMove, [&] { move(state.nodes, state.points, state.shape); });
  timed(kDeform, [&] {
    deform(state.points, state.nodes, state.shape, scratch.delta_ln_J, scratch.delta_div_w,
           !settings.dry, settings.lme.metric);
  });
  if (!settings.dry) {  // dry: p stays 0
    timed(kPorePressure, [&] {
      if (settings.hold_pore_pressure) {
        // drained settling of the geostatic stage: p held, the porosity follows J (deform)
      } else if (settings.nodal_pressure_smoothing) {
        update_pore_pressure_nodal(state.points, state.shape, settings, scratch);
      } else {
        update_pore_pressure(state.points, scratch.delta_ln_J, scratch.delta_div_w,
                             settings.water_bulk_modulus, settings.grain_bulk_modulus);
      }
      update_permeability(state.points, settings.permeability_law, settings.permeability0);
    });
  }
  timed(kReconnect, [&] { reconnect(state, settings, boundaries); });
  timed(kLumpMasses, [&] { lump_masses(state, settings, scratch); });
  timed(kEffectiveStress, [&] { effective_stress(state.points, settings, scratch); });
}

bool explicit_step(State& state, const Settings& settings, const Boundaries& boundaries,
                   Scratch& scratch, double dt, PhaseSeconds& seconds) {
  const double t = state.time;
  auto timed = [&seconds](Phase phase, auto&& run) { otm::timed(seconds, phase, run); };
  bool finite = true;
  const int dofs = settings.dry ? 2 : 4;
  timed(kPredict, [&] { predict(state.nodes, boundaries, t, dt, dofs); });
  advance_configuration(state, settings, boundaries, scratch, seconds);
  timed(kAccelerations,
        [&] { finite = accelerations(state, settings, boundaries, scratch, t + dt, dt); });
  timed(kCorrect, [&] { correct(state.nodes, boundaries, dt, dofs); });
  state.time = t + dt;
  ++state.step;
  return finite;
}

void initialise(State& state, const Settings& settings, const Boundaries& boundaries,
                Scratch& scratch) {
  reconnect(state, settings, boundaries);
  lump_masses(state, settings, scratch);
  effective_stress(state.points, settings, scratch);
}

}  // namespace otm
