#include "schemes/implicit/frozen_step.hpp"

#include <array>
#include <cmath>

#include "physics/materials/state_return.hpp"
#include "physics/mixture.hpp"
#include "physics/permeability.hpp"
#include "step/phases.hpp"

namespace otm {

namespace {

using Vec2 = std::array<double, 2>;

// Newmark's accelerations and velocities at t_{n+1} of one dof, and their derivatives.
struct Kinematics {
  double a_of_increment;  // da / d(increment) = 1 / (beta dt^2)
  double v_of_increment;  // dv / d(increment) = gamma / (beta dt)
};

Kinematics kinematics(const FrozenStep& s) {
  const double b = s.newmark.beta, dt = s.dt;
  return {1.0 / (b * dt * dt), s.newmark.gamma / (b * dt)};
}

double acceleration(const FrozenStep& s, double increment, double v, double a) {
  return newmark_acceleration(s.newmark, s.dt, increment, v, a);
}

double velocity(const FrozenStep& s, double a_next, double v, double a) {
  return newmark_velocity(s.newmark, s.dt, a_next, v, a);
}

// The nodal accelerations (u, w) and the relative water velocity at t_{n+1}; with magnitudes,
// also the same formulas evaluated on absolute values (the size of what cancels in them).
struct NodeMotion {
  std::vector<Vec2> au, aw, wdot, vu;
  std::vector<Vec2> au_size, aw_size, wdot_size, vu_size;
};

double acceleration_size(const FrozenStep& s, double increment, double v, double a) {
  const double b = s.newmark.beta, dt = s.dt;
  return (std::abs(increment) + dt * std::abs(v) + dt * dt * std::abs(0.5 - b) * std::abs(a)) /
         (b * dt * dt);
}

double velocity_size(const FrozenStep& s, double a_next_size, double v, double a) {
  const double g = s.newmark.gamma;
  return std::abs(v) + s.dt * (std::abs(1.0 - g) * std::abs(a) + g * a_next_size);
}

// Every node's accelerations (u, w) and relative water velocity at t_{n+1} by Newmark's
// formulas, or (Sizes) by the same formulas on absolute values.
template <bool Sizes>
void newmark_motion(const FrozenStep& s, const Eigen::VectorXd& x, int per_node,
                    std::vector<Vec2>& au, std::vector<Vec2>& aw, std::vector<Vec2>& wdot,
                    std::vector<Vec2>& vu) {
  const auto acceleration_of = [&s](double increment, double v, double a) {
    return Sizes ? acceleration_size(s, increment, v, a) : acceleration(s, increment, v, a);
  };
  const auto velocity_of = [&s](double a_next, double v, double a) {
    return Sizes ? velocity_size(s, a_next, v, a) : velocity(s, a_next, v, a);
  };
  const Nodes& n = s.start.nodes;
  au.resize(n.count);
  vu.resize(n.count);
  aw.assign(n.count, {0.0, 0.0});
  wdot.assign(n.count, {0.0, 0.0});
  for (std::size_t a = 0; a < n.count; ++a) {
    const Eigen::Index i = static_cast<Eigen::Index>(per_node * a);
    au[a] = {acceleration_of(x[i], n.vx[a], n.ax[a]), acceleration_of(x[i + 1], n.vy[a], n.ay[a])};
    vu[a] = {velocity_of(au[a][0], n.vx[a], n.ax[a]), velocity_of(au[a][1], n.vy[a], n.ay[a])};
    if (per_node == 4) {
      aw[a] = {acceleration_of(x[i + 2], n.wvx[a], n.wax[a]),
               acceleration_of(x[i + 3], n.wvy[a], n.way[a])};
      wdot[a] = {velocity_of(aw[a][0], n.wvx[a], n.wax[a]),
                 velocity_of(aw[a][1], n.wvy[a], n.way[a])};
    }
  }
}

NodeMotion node_motion(const FrozenStep& s, const Eigen::VectorXd& x, int per_node,
                       bool magnitudes = false) {
  NodeMotion m;
  newmark_motion<false>(s, x, per_node, m.au, m.aw, m.wdot, m.vu);
  if (magnitudes)
    newmark_motion<true>(s, x, per_node, m.au_size, m.aw_size, m.wdot_size, m.vu_size);
  return m;
}

// Quasi-static: no accelerations, no relative water velocity.
NodeMotion at_rest(std::size_t count, bool magnitudes) {
  NodeMotion m;
  m.au.assign(count, {0.0, 0.0});
  m.aw.assign(count, {0.0, 0.0});
  m.wdot.assign(count, {0.0, 0.0});
  m.vu.assign(count, {0.0, 0.0});
  if (magnitudes) m.au_size = m.aw_size = m.wdot_size = m.vu_size = m.au;
  return m;
}

NodeMotion motion_of(const FrozenStep& s, const Eigen::VectorXd& x, int per_node,
                     bool magnitudes = false) {
  return s.mode == FrozenMode::dynamic ? node_motion(s, x, per_node, magnitudes)
                                       : at_rest(s.start.nodes.count, magnitudes);
}

// A material point at the iterate.
struct PointIterate {
  Tensor2 dF, dF_inv;
  double J_d = 1.0, V = 0.0, V_n = 0.0, V0 = 0.0;
  double n = 0.0, Q = 0.0, dQ_dn = 0.0, p = 0.0, log_change = 0.0;  // log_change: ln J_d + div dw
  // The modulus of p's own response to log_change and its porosity derivative: Q, or with the
  // pressure projection the point part's (1 - alpha) Q.
  double Q_point = 0.0, dQ_point_dn = 0.0;
  double p_size = 0.0;  // |p_n| + Q (|ln J_d| + sum |dw_a . g_a|): the size of what p sums
  double k = 0.0, dk_dJd = 0.0;
  double mass = 0.0, mass_w = 0.0, mass_n = 0.0, drag = 0.0;
  SymTensor b, tau;        // b: the trial b^e of a state-based model, else F F^T
  StateReturn state;       // state-based: the return map from the committed state
  SpatialTangent dtau_db;  // state-based, with the tangent: d tau / d b
  std::vector<Vec2> h;     // dF^-T g of each entry
  std::vector<Vec2> ht;    // consistent integration: the test gradients dF^-T (g + xi_a N)
  // The test-function gradient of an entry in the forces (h itself under point integration).
  const Vec2& test(int entry) const { return ht.empty() ? h[entry] : ht[entry]; }
};

// grad du and div dw of point p at the iterate, on the step start's gradients.
struct StepGradient {
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0, div_w = 0.0, div_w_size = 0.0;
  // ln J_d from J_d - 1 (log1p), not from J_d: its absolute precision is then relative to the
  // volume change, and Q times it stays far below the step's pore-pressure change.
  double log_Jd() const { return std::log1p(xx + yy + xx * yy - xy * yx); }
};

StepGradient step_gradient(const FrozenStep& s, std::size_t p, const Eigen::VectorXd& x,
                           int per_node) {
  const ShapeTable& t = s.start.shape;
  StepGradient g;
  for (int e = t.offset[p]; e < t.offset[p + 1]; ++e) {
    const Eigen::Index i = static_cast<Eigen::Index>(per_node * t.node[e]);
    g.xx += x[i] * t.dNdx[e];
    g.xy += x[i] * t.dNdy[e];
    g.yx += x[i + 1] * t.dNdx[e];
    g.yy += x[i + 1] * t.dNdy[e];
    if (per_node == 4) {
      g.div_w += x[i + 2] * t.dNdx[e] + x[i + 3] * t.dNdy[e];
      g.div_w_size += std::abs(x[i + 2] * t.dNdx[e]) + std::abs(x[i + 3] * t.dNdy[e]);
    }
  }
  return g;
}

// The pressure projection over the step (step/phases.hpp, phase 4''), with the step start's
// shape functions and weights: per point alpha and V alpha, per node the lumped compliance
// m_b = sum N V alpha / Q, and at the iterate the nodal part's increment
// dP_b = -sum N V alpha (ln J_d + div dw) / m_b.
struct Projection {
  std::vector<double> alpha, weight;          // per point
  std::vector<double> compliance, increment;  // per node
};

Projection frozen_projection_weights(const FrozenStep& s) {
  const Points& pt = s.start.points;
  const ShapeTable& t = s.start.shape;
  const Settings& set = s.settings;
  Projection proj;
  proj.alpha.resize(pt.count);
  proj.weight.resize(pt.count);
  Array point_compliance(pt.count);
  projection_weights(pt, set, proj.alpha, proj.weight, point_compliance);
  proj.compliance.assign(s.start.nodes.count, 0.0);
  for (std::size_t a = 0; a < s.start.nodes.count; ++a) {
    for (int k = t.node_offset[a]; k < t.node_offset[a + 1]; ++k)
      proj.compliance[a] += t.N[t.node_entry[k]] * point_compliance[t.node_entry_point[k]];
  }
  return proj;
}

Projection projection_at(const FrozenStep& s, const Eigen::VectorXd& x, int per_node) {
  Projection proj = frozen_projection_weights(s);
  const ShapeTable& t = s.start.shape;
  const std::size_t np = s.start.points.count;
  std::vector<double> strain(np);
  for (std::size_t p = 0; p < np; ++p) {
    const StepGradient g = step_gradient(s, p, x, per_node);
    strain[p] = proj.weight[p] * (g.log_Jd() + g.div_w);
  }
  proj.increment.assign(s.start.nodes.count, 0.0);
  for (std::size_t a = 0; a < s.start.nodes.count; ++a) {
    double sum = 0.0;
    for (int k = t.node_offset[a]; k < t.node_offset[a + 1]; ++k)
      sum += t.N[t.node_entry[k]] * strain[t.node_entry_point[k]];
    if (proj.compliance[a] > 0.0) proj.increment[a] = -sum / proj.compliance[a];
  }
  return proj;
}

PointIterate evaluate(const FrozenStep& s, std::size_t p, const Eigen::VectorXd& x, int per_node,
                      const Projection* projection = nullptr, bool with_tangent = false) {
  const ShapeTable& t = s.start.shape;
  const Points& pt = s.start.points;
  const Settings& set = s.settings;
  PointIterate r;
  const StepGradient step = step_gradient(s, p, x, per_node);
  const double gxx = step.xx, gxy = step.xy, gyx = step.yx, gyy = step.yy;
  const double div_w = step.div_w, div_w_size = step.div_w_size;
  r.dF = {1.0 + gxx, gxy, gyx, 1.0 + gyy};
  r.J_d = r.dF.det();
  const double inv = 1.0 / r.J_d;
  r.dF_inv = {r.dF.yy * inv, -r.dF.xy * inv, -r.dF.yx * inv, r.dF.xx * inv};
  for (int e = t.offset[p]; e < t.offset[p + 1]; ++e) {
    r.h.push_back({r.dF_inv.xx * t.dNdx[e] + r.dF_inv.yx * t.dNdy[e],
                   r.dF_inv.xy * t.dNdx[e] + r.dF_inv.yy * t.dNdy[e]});
  }
  if (set.consistent_integration) {
    // The step start's corrections xi_a, pushed forward with the gradient they correct: under a
    // homogeneous dF the boundary integral, sum V grad N and sum V N of xi's definition transform
    // so that xi -> dF^-T xi.
    const IntegrationCorrection& c = s.start.integration;
    for (int e = t.offset[p]; e < t.offset[p + 1]; ++e) {
      const int a = t.node[e];
      const double gx = t.dNdx[e] + c.xi_x[a] * t.N[e], gy = t.dNdy[e] + c.xi_y[a] * t.N[e];
      r.ht.push_back({r.dF_inv.xx * gx + r.dF_inv.yx * gy, r.dF_inv.xy * gx + r.dF_inv.yy * gy});
    }
  }
  r.V_n = pt.volume[p];
  r.V0 = pt.volume0[p];
  r.V = r.J_d * r.V_n;
  const double J = r.J_d * pt.J[p];
  r.n = porosity_from_J(pt.porosity0[p], J);
  if (is_state_based(set.material)) {
    // The return from the committed state (b^e_n, c_n, plastic strain, p'_c), which stays as it
    // is.
    const PlasticState committed{{pt.be_xx[p], pt.be_yy[p], pt.be_zz[p], pt.be_xy[p]},
                                 pt.cohesion[p],
                                 pt.plastic_strain[p],
                                 pt.preconsolidation[p]};
    r.state = state_return(set.material, r.dF, committed, with_tangent ? &r.dtau_db : nullptr);
    r.b = r.state.trial_b;
    r.tau = r.state.tau;
  } else {
    const Tensor2 Fn{pt.Fxx[p], pt.Fxy[p], pt.Fyx[p], pt.Fyy[p]};
    const Tensor2& f = r.dF;
    const Tensor2 F{f.xx * Fn.xx + f.xy * Fn.yx, f.xx * Fn.xy + f.xy * Fn.yy,
                    f.yx * Fn.xx + f.yy * Fn.yx, f.yx * Fn.xy + f.yy * Fn.yy};
    r.b = left_cauchy_green(F);
    r.tau = kirchhoff_stress(set.material, F);
  }
  if (set.dry) {
    r.mass = (1.0 - r.n) * set.solid_density * r.V;
    return r;
  }
  r.Q = storage_modulus(r.n, set.water_bulk_modulus, set.grain_bulk_modulus);
  r.dQ_dn = -r.Q * r.Q * (1.0 / set.water_bulk_modulus - 1.0 / set.grain_bulk_modulus);
  const double log_Jd = step.log_Jd();
  r.log_change = log_Jd + div_w;
  const bool drained = s.mode == FrozenMode::drained;
  r.Q_point = r.Q;
  r.dQ_point_dn = r.dQ_dn;
  if (projection) {
    // The step start's p plus the point part's increment and alpha sum N (the nodal part's
    // increment), as the explicit update (step/pore_pressure.cpp) advances it.
    const double alpha = projection->alpha[p];
    r.Q_point = (1.0 - alpha) * r.Q;
    r.dQ_point_dn = (1.0 - alpha) * r.dQ_dn;
    double nodal = 0.0, nodal_size = 0.0;
    for (int e = t.offset[p]; e < t.offset[p + 1]; ++e) {
      const int a = t.node[e];
      nodal += t.N[e] * projection->increment[a];
      nodal_size += t.N[e] * std::abs(projection->increment[a]);
    }
    r.p = pt.pore_pressure[p] - r.Q_point * r.log_change + alpha * nodal;
    r.p_size = std::abs(pt.pore_pressure[p]) + r.Q_point * (std::abs(log_Jd) + div_w_size) +
               alpha * nodal_size;
  } else {
    r.p = drained ? pt.pore_pressure[p] : pt.pore_pressure[p] - r.Q * r.log_change;
    r.p_size =
        std::abs(pt.pore_pressure[p]) + (drained ? 0.0 : r.Q * (std::abs(log_Jd) + div_w_size));
  }
  r.k = hydraulic_conductivity(set.permeability_law, set.permeability0, pt.porosity0[p], J);
  r.dk_dJd = pt.J[p] * hydraulic_conductivity_derivative(set.permeability_law, set.permeability0,
                                                         pt.porosity0[p], J);
  const double rho_w = set.water_density;
  r.mass = mixture_density(r.n, rho_w, set.solid_density) * r.V;
  r.mass_w = rho_w * r.V;
  r.mass_n = rho_w * r.V / r.n;
  r.drag = drag_coefficient(rho_w, r.k) * r.V;
  return r;
}

Vec2 effective_gravity(const FrozenStep& s) {
  const double t = s.start.time + s.dt;
  return {s.boundaries.gravity[0] - base_acceleration_at(s.boundaries, t), s.boundaries.gravity[1]};
}

// Mass-proportional damping alpha [1/s] (solver.mass_damping): the force alpha M [v; wdot] on
// both equations at Newmark's velocities of t_{n+1}, with the residual's masses at the
// iterate; none in a quasi-static step.
double damping_rate(const FrozenStep& s) {
  return s.mode == FrozenMode::dynamic ? s.settings.mass_damping : 0.0;
}

// The absorbing boundaries' dashpots act on velocities: none in a quasi-static step.
const std::vector<AbsorbingBoundary>& dashpots(const FrozenStep& s) {
  static const std::vector<AbsorbingBoundary> none;
  return s.mode == FrozenMode::dynamic ? s.boundaries.absorbing_boundaries : none;
}

Vec2 node_position(const FrozenStep& s, const Eigen::VectorXd& x, int per_node, int a) {
  const Eigen::Index i = static_cast<Eigen::Index>(per_node * a);
  return {s.start.nodes.x[a] + x[i], s.start.nodes.y[a] + x[i + 1]};
}

// Newmark's velocity of u at t_{n+1} of node a, and the same formula on absolute values.
Vec2 node_velocity(const FrozenStep& s, const Eigen::VectorXd& x, int per_node, int a) {
  const Nodes& n = s.start.nodes;
  const Eigen::Index i = static_cast<Eigen::Index>(per_node * a);
  return {velocity(s, acceleration(s, x[i], n.vx[a], n.ax[a]), n.vx[a], n.ax[a]),
          velocity(s, acceleration(s, x[i + 1], n.vy[a], n.ay[a]), n.vy[a], n.ay[a])};
}

Vec2 node_velocity_size(const FrozenStep& s, const Eigen::VectorXd& x, int per_node, int a) {
  const Nodes& n = s.start.nodes;
  const Eigen::Index i = static_cast<Eigen::Index>(per_node * a);
  return {velocity_size(s, acceleration_size(s, x[i], n.vx[a], n.ax[a]), n.vx[a], n.ax[a]),
          velocity_size(s, acceleration_size(s, x[i + 1], n.vy[a], n.ay[a]), n.vy[a], n.ay[a])};
}

}  // namespace

double newmark_acceleration(const NewmarkParameters& p, double dt, double increment, double v,
                            double a) {
  return (increment - dt * v - dt * dt * (0.5 - p.beta) * a) / (p.beta * dt * dt);
}

double newmark_velocity(const NewmarkParameters& p, double dt, double a_next, double v, double a) {
  return v + dt * ((1.0 - p.gamma) * a + p.gamma * a_next);
}

bool pressure_projected(const FrozenStep& s) {
  return s.settings.pressure_projection && !s.settings.dry && s.mode != FrozenMode::drained;
}

int dofs_per_node(const Settings& settings) {
  return settings.dry ? 2 : 4;
}

int dofs_per_node(const FrozenStep& step) {
  return step.mode == FrozenMode::dynamic ? dofs_per_node(step.settings) : 2;
}

void frozen_lumped_masses(const FrozenStep& s, const Eigen::VectorXd& x, LumpedMasses& out) {
  const int per = dofs_per_node(s);
  const ShapeTable& t = s.start.shape;
  const std::size_t nn = s.start.nodes.count;
  out.mass.assign(nn, 0.0);
  out.mass_water.assign(nn, 0.0);
  out.mass_water_over_n.assign(nn, 0.0);
  out.drag.assign(nn, 0.0);
  for (std::size_t p = 0; p < s.start.points.count; ++p) {
    const PointIterate r = evaluate(s, p, x, per);
    for (int e = t.offset[p]; e < t.offset[p + 1]; ++e) {
      const int a = t.node[e];
      const double N = t.N[e];
      out.mass[a] += N * r.mass;
      out.mass_water[a] += N * r.mass_w;
      out.mass_water_over_n[a] += N * r.mass_n;
      out.drag[a] += N * r.drag;
    }
  }
}

void frozen_residual(const FrozenStep& s, const Eigen::VectorXd& x, Eigen::VectorXd& R,
                     Eigen::VectorXd* size, std::vector<StateReturn>* returns) {
  const int per = dofs_per_node(s);
  const bool wet = per == 4;
  const ShapeTable& t = s.start.shape;
  R.setZero(x.size());
  if (size) size->setZero(x.size());
  if (s.fixed_force) {
    R -= *s.fixed_force;
    if (size) *size += s.fixed_force->cwiseAbs();
  }
  const NodeMotion motion = motion_of(s, x, per, size != nullptr);
  const Vec2 g = effective_gravity(s);
  const Vec2 g_size = {std::abs(g[0]), std::abs(g[1])};
  const double damping = damping_rate(s);
  const bool state_based = is_state_based(s.settings.material);
  if (returns) returns->resize(state_based ? s.start.points.count : 0);
  const bool with_projection = pressure_projected(s);
  const Projection projection = with_projection ? projection_at(s, x, per) : Projection{};
  for (std::size_t p = 0; p < s.start.points.count; ++p) {
    const PointIterate r = evaluate(s, p, x, per, with_projection ? &projection : nullptr);
    if (returns && state_based) (*returns)[p] = r.state;
    for (int e = t.offset[p], k = 0; e < t.offset[p + 1]; ++e, ++k) {
      const int a = t.node[e];
      const double N = t.N[e];
      const Vec2& h = r.test(k);
      const Eigen::Index i = static_cast<Eigen::Index>(per * a);
      for (int d = 0; d < 2; ++d) {
        const double inertia_u = r.mass * (motion.au[a][d] - g[d]) + r.mass_w * motion.aw[a][d];
        R[i + d] += N * inertia_u;
      }
      R[i] += r.V0 * (r.tau.xx * h[0] + r.tau.xy * h[1]) - r.V * r.p * h[0];
      R[i + 1] += r.V0 * (r.tau.xy * h[0] + r.tau.yy * h[1]) - r.V * r.p * h[1];
      if (damping > 0.0) {
        for (int d = 0; d < 2; ++d) {
          R[i + d] += N * damping * (r.mass * motion.vu[a][d] + r.mass_w * motion.wdot[a][d]);
          if (wet)
            R[i + 2 + d] +=
                N * damping * (r.mass_w * motion.vu[a][d] + r.mass_n * motion.wdot[a][d]);
          if (!size) continue;
          (*size)[i + d] +=
              N * damping * (r.mass * motion.vu_size[a][d] + r.mass_w * motion.wdot_size[a][d]);
          if (wet)
            (*size)[i + 2 + d] +=
                N * damping * (r.mass_w * motion.vu_size[a][d] + r.mass_n * motion.wdot_size[a][d]);
        }
      }
      if (size) {
        const Vec2 ha = {std::abs(h[0]), std::abs(h[1])};
        const double txx = std::abs(r.tau.xx), txy = std::abs(r.tau.xy), tyy = std::abs(r.tau.yy);
        for (int d = 0; d < 2; ++d) {
          const double inertia =
              r.mass * (motion.au_size[a][d] + g_size[d]) + r.mass_w * motion.aw_size[a][d];
          (*size)[i + d] += N * inertia + r.V * r.p_size * ha[d];
        }
        (*size)[i] += r.V0 * (txx * ha[0] + txy * ha[1]);
        (*size)[i + 1] += r.V0 * (txy * ha[0] + tyy * ha[1]);
      }
      if (!wet) continue;
      for (int d = 0; d < 2; ++d) {
        R[i + 2 + d] += N * (r.mass_w * (motion.au[a][d] - g[d]) + r.mass_n * motion.aw[a][d] +
                             r.drag * motion.wdot[a][d]) -
                        r.V * r.p * h[d];
        if (size) {
          (*size)[i + 2 + d] +=
              N * (r.mass_w * (motion.au_size[a][d] + g_size[d]) + r.mass_n * motion.aw_size[a][d] +
                   r.drag * motion.wdot_size[a][d]) +
              r.V * r.p_size * std::abs(h[d]);
        }
      }
    }
  }
  const double t_next = s.start.time + s.dt;
  for (const TractionLoad& load : s.boundaries.loads) {
    const double scale = load.time_function(t_next);
    for (const auto& [a, b] : load.segments) {
      const Vec2 xa = node_position(s, x, per, a), xb = node_position(s, x, per, b);
      const double length = std::hypot(xb[0] - xa[0], xb[1] - xa[1]);
      for (const int node : {a, b}) {
        for (int d = 0; d < 2; ++d) {
          const Eigen::Index i = static_cast<Eigen::Index>(per * node + d);
          R[i] -= 0.5 * length * load.traction[d] * scale;
          if (size) (*size)[i] += 0.5 * length * std::abs(load.traction[d] * scale);
        }
      }
    }
  }
  // Lysmer-Kuhlemeyer dashpots on the mixture equation, the explicit loop's dashpot_forces: it
  // evaluates them after moving the nodes to t_{n+1}, so on the current segment geometry (here
  // the iterate's node positions), at the velocities of t_{n+1} (there the predicted ones, here
  // Newmark's of the iterate). Per segment end, -L/2 (Z_n (v.n) n + Z_t (v.t) t).
  for (const AbsorbingBoundary& bc : dashpots(s)) {
    for (const auto& [a, b] : bc.segments) {
      const Vec2 xa = node_position(s, x, per, a), xb = node_position(s, x, per, b);
      const double dx = xb[0] - xa[0], dy = xb[1] - xa[1];
      const double length = std::hypot(dx, dy);
      const double tx = dx / length, ty = dy / length;  // tangent; outward normal (ty, -tx)
      for (const int node : {a, b}) {
        const Vec2 v = node_velocity(s, x, per, node);
        const double vn = v[0] * ty - v[1] * tx, vt = v[0] * tx + v[1] * ty;
        const double fn = -0.5 * length * bc.normal_impedance * vn;
        const double ft = -0.5 * length * bc.shear_impedance * vt;
        const Eigen::Index i = static_cast<Eigen::Index>(per * node);
        R[i] -= fn * ty + ft * tx;
        R[i + 1] -= -fn * tx + ft * ty;
        if (size) {
          const Vec2 vs = node_velocity_size(s, x, per, node);
          const double atx = std::abs(tx), aty = std::abs(ty);
          const double fn_size = 0.5 * length * bc.normal_impedance * (vs[0] * aty + vs[1] * atx);
          const double ft_size = 0.5 * length * bc.shear_impedance * (vs[0] * atx + vs[1] * aty);
          (*size)[i] += fn_size * aty + ft_size * atx;
          (*size)[i + 1] += fn_size * atx + ft_size * aty;
        }
      }
    }
  }
  if (!wet) return;
  for (const PorePressureBoundary& bc : s.boundaries.pore_pressure_boundaries) {
    for (const auto& [a, b] : bc.segments) {
      const Vec2 xa = node_position(s, x, per, a), xb = node_position(s, x, per, b);
      for (const int node : {a, b}) {
        const Eigen::Index i = static_cast<Eigen::Index>(per * node);
        R[i + 2] += 0.5 * bc.pore_pressure * (xb[1] - xa[1]);
        R[i + 3] -= 0.5 * bc.pore_pressure * (xb[0] - xa[0]);
        if (size) {
          (*size)[i + 2] += 0.5 * std::abs(bc.pore_pressure * (xb[1] - xa[1]));
          (*size)[i + 3] += 0.5 * std::abs(bc.pore_pressure * (xb[0] - xa[0]));
        }
      }
    }
  }
}

template <class Sink>
void frozen_tangent(const FrozenStep& s, const Eigen::VectorXd& x, Sink& sink) {
  const int per = dofs_per_node(s);
  const bool wet = per == 4;           // w solved
  const bool water = !s.settings.dry;  // p and the water's mass
  const bool dynamic = s.mode == FrozenMode::dynamic;
  const ShapeTable& t = s.start.shape;
  const NodeMotion motion = motion_of(s, x, per);
  const Kinematics kin = kinematics(s);
  const Vec2 g = effective_gravity(s);
  const double damping = damping_rate(s);
  const double rho_w = s.settings.water_density;
  auto add = [&](int row_node, int row_dof, int col_node, int col_dof, double value) {
    sink.add(static_cast<Eigen::Index>(per * row_node + row_dof),
             static_cast<Eigen::Index>(per * col_node + col_dof), value);
  };
  // The projection's nodal part couples every point to the points of its nodes: with the
  // pressure rows -sum_p V p h_a, dp_p = alpha_p sum_b N_pb dP_b and dP_b = -sum_q N_qb V_q
  // alpha_q d(ln J_d + div dw)_q / m_b, its block is G1^T diag(1 / m_b) G2 with
  // G1[b, (a, d)] = sum_p V_p alpha_p N_pb h_a,d (the pressure rows' test gradients) and
  // G2[b, (c, k)] = sum_q N_qb V_q alpha_q d(ln J_d + div dw)_q / d x_(c,k).
  const bool with_projection = pressure_projected(s);
  const Projection projection = with_projection ? projection_at(s, x, per) : Projection{};
  std::vector<Eigen::Triplet<double>> g1, g2;
  const bool state_based = is_state_based(s.settings.material);
  for (std::size_t p = 0; p < s.start.points.count; ++p) {
    const PointIterate r = evaluate(s, p, x, per, with_projection ? &projection : nullptr, true);
    const int first = t.offset[p], count = t.offset[p + 1] - first;
    // d(point quantity) / d J_d, times dJ_d/d(du_b,k) = J_d h_b,k below.
    double dmass = 0.0, dmass_w = 0.0, dmass_n = 0.0, ddrag = 0.0, dp_dJd = 0.0;
    if (water) {
      dmass = rho_w * r.V_n;  // (1 - n) V is constant: only the water's volume changes
      dmass_w = rho_w * r.V_n;
      dmass_n = rho_w * r.V_n * (2.0 * r.n - 1.0) / (r.n * r.n);
      ddrag = rho_w * kStandardGravity * (r.V_n / r.k - r.V * r.dk_dJd / (r.k * r.k));
      const double dn_dJd = (1.0 - r.n) / r.J_d;
      dp_dJd = s.mode == FrozenMode::drained
                   ? 0.0
                   : -r.dQ_point_dn * dn_dJd * r.log_change - r.Q_point / r.J_d;
    }
    if (with_projection) {
      const double alpha = projection.alpha[p], weight = projection.weight[p];
      for (int j = 0; j < count; ++j) {
        const int b = t.node[first + j];
        const double N = t.N[first + j];
        for (int i = 0; i < count; ++i) {
          const int a = t.node[first + i];
          const Vec2& ha = r.test(i);
          const Vec2& hc = r.h[i];
          const double gc[2] = {t.dNdx[first + i], t.dNdy[first + i]};
          for (int d = 0; d < 2; ++d) {
            const double test = r.V * alpha * N * ha[d];
            g1.emplace_back(b, per * a + d, test);
            g2.emplace_back(b, per * a + d, N * weight * hc[d]);
            if (!wet) continue;
            g1.emplace_back(b, per * a + 2 + d, test);
            g2.emplace_back(b, per * a + 2 + d, N * weight * gc[d]);
          }
        }
      }
    }
    // Inertia and drag of the point's own nodes (the Newmark diagonal).
    for (int i = 0; i < count && dynamic; ++i) {
      const int a = t.node[first + i];
      const double N = t.N[first + i];
      for (int d = 0; d < 2; ++d) {
        add(a, d, a, d, N * r.mass * kin.a_of_increment);
        if (!wet) continue;
        add(a, d, a, 2 + d, N * r.mass_w * kin.a_of_increment);
        add(a, 2 + d, a, d, N * r.mass_w * kin.a_of_increment);
        add(a, 2 + d, a, 2 + d, N * (r.mass_n * kin.a_of_increment + r.drag * kin.v_of_increment));
      }
      // Mass damping alpha M v at Newmark's velocities: dv / d(increment) = gamma / (beta dt).
      for (int d = 0; d < 2 && damping > 0.0; ++d) {
        const double c = N * damping * kin.v_of_increment;
        add(a, d, a, d, c * r.mass);
        if (!wet) continue;
        add(a, d, a, 2 + d, c * r.mass_w);
        add(a, 2 + d, a, d, c * r.mass_w);
        add(a, 2 + d, a, 2 + d, c * r.mass_n);
      }
    }
    for (int j = 0; j < count; ++j) {
      const int node_b = t.node[first + j];
      const Vec2& hb = r.h[j];
      const double gbx = t.dNdx[first + j], gby = t.dNdy[first + j];
      for (int k = 0; k < 2; ++k) {
        // Column du_b,k: l = e_k (x) h_b, db = l b + b l^T, dJ_d = J_d h_b,k, dh_a = -h_a,k h_b.
        const double bh0 = r.b.xx * hb[0] + r.b.xy * hb[1], bh1 = r.b.xy * hb[0] + r.b.yy * hb[1];
        const SymTensor db =
            k == 0 ? SymTensor{2.0 * bh0, 0.0, 0.0, bh1} : SymTensor{0.0, 2.0 * bh1, 0.0, bh0};
        const SymTensor dtau = state_based
                                   ? r.dtau_db.apply(db)
                                   : kirchhoff_stress_derivative(s.settings.material, r.b, db, 0.0);
        const double th0 = r.tau.xx * hb[0] + r.tau.xy * hb[1];
        const double th1 = r.tau.xy * hb[0] + r.tau.yy * hb[1];
        const double dJd = r.J_d * hb[k];
        const double dV = r.V * hb[k];
        const double dp = dp_dJd * dJd;
        for (int i = 0; i < count; ++i) {
          const int a = t.node[first + i];
          const Vec2& ha = r.test(i);
          const double N = t.N[first + i];
          const double hak = ha[k];
          // Skeleton: V0 (dtau h_a - h_a,k tau h_b).
          double fu[2] = {r.V0 * (dtau.xx * ha[0] + dtau.xy * ha[1] - hak * th0),
                          r.V0 * (dtau.xy * ha[0] + dtau.yy * ha[1] - hak * th1)};
          double fw[2] = {0.0, 0.0};
          if (water) {
            // Pressure: -d(V p h_a) = -[(dV p + V dp) h_a - V p h_a,k h_b].
            const double scalar = dV * r.p + r.V * dp;
            for (int d = 0; d < 2; ++d) {
              const double dpressure = scalar * ha[d] - r.V * r.p * hak * hb[d];
              fu[d] -= dpressure;
              fw[d] -= dpressure;
              // Masses and drag through V, n and k.
              fu[d] += N * (dmass * (motion.au[a][d] - g[d]) + dmass_w * motion.aw[a][d]) * dJd;
              fw[d] += N *
                       (dmass_w * (motion.au[a][d] - g[d]) + dmass_n * motion.aw[a][d] +
                        ddrag * motion.wdot[a][d]) *
                       dJd;
              if (damping > 0.0) {
                fu[d] +=
                    N * damping * (dmass * motion.vu[a][d] + dmass_w * motion.wdot[a][d]) * dJd;
                fw[d] +=
                    N * damping * (dmass_w * motion.vu[a][d] + dmass_n * motion.wdot[a][d]) * dJd;
              }
            }
          }
          add(a, 0, node_b, k, fu[0]);
          add(a, 1, node_b, k, fu[1]);
          if (wet) {
            add(a, 2, node_b, k, fw[0]);
            add(a, 3, node_b, k, fw[1]);
          }
        }
        if (!wet) continue;
        // Column dw_b,k: d(div dw) = g_b,k, dp = -Q g_b,k: -d(V p h_a) = V Q g_b,k h_a.
        const double gbk = k == 0 ? gbx : gby;
        for (int i = 0; i < count; ++i) {
          const int a = t.node[first + i];
          const Vec2& ha = r.test(i);
          for (int d = 0; d < 2; ++d) {
            const double value = r.V * r.Q_point * gbk * ha[d];
            add(a, d, node_b, 2 + k, value);
            add(a, 2 + d, node_b, 2 + k, value);
          }
        }
      }
    }
  }
  if (with_projection) {
    const Eigen::Index nodes = static_cast<Eigen::Index>(s.start.nodes.count);
    const Eigen::Index dofs = per * nodes;
    Eigen::SparseMatrix<double> G1(nodes, dofs), G2(nodes, dofs);
    G1.setFromTriplets(g1.begin(), g1.end());
    G2.setFromTriplets(g2.begin(), g2.end());
    Eigen::VectorXd inverse(nodes);
    for (Eigen::Index b = 0; b < nodes; ++b) {
      const double m = projection.compliance[static_cast<std::size_t>(b)];
      inverse[b] = m > 0.0 ? 1.0 / m : 0.0;
    }
    // Every structural entry is kept (no pruning), so the sequence depends on the connectivity
    // alone, as the sinks need.
    const Eigen::SparseMatrix<double> scaled = inverse.asDiagonal() * G2;
    const Eigen::SparseMatrix<double> test_side = G1.transpose();
    const Eigen::SparseMatrix<double> block = test_side * scaled;
    for (Eigen::Index col = 0; col < block.outerSize(); ++col)
      for (Eigen::SparseMatrix<double>::InnerIterator it(block, col); it; ++it)
        sink.add(it.row(), it.col(), it.value());
  }
  const double t_next = s.start.time + s.dt;
  for (const TractionLoad& load : s.boundaries.loads) {
    const double scale = load.time_function(t_next);
    for (const auto& [a, b] : load.segments) {
      const Vec2 xa = node_position(s, x, per, a), xb = node_position(s, x, per, b);
      const double dx = xb[0] - xa[0], dy = xb[1] - xa[1];
      const double length = std::hypot(dx, dy);
      const double ux = dx / length, uy = dy / length;  // dL/dx_b = -dL/dx_a
      for (const int node : {a, b}) {
        for (int d = 0; d < 2; ++d) {
          const double f = -0.5 * load.traction[d] * scale;
          add(node, d, b, 0, f * ux);
          add(node, d, b, 1, f * uy);
          add(node, d, a, 0, -f * ux);
          add(node, d, a, 1, -f * uy);
        }
      }
    }
  }
  // Dashpots: with m = L n = (dy, -dx) the force on a segment end is
  // f = -1/2 (Z_t L v + (Z_n - Z_t) (v.m) m / L); R holds -f. Its velocity derivative times
  // dv/d(du) = gamma / (beta dt) on the node's own column, and its geometry derivative on the
  // columns of both segment ends (dL/dx_b = the tangent t, dm/dx_b = P = [0 1; -1 0], d(v.m)/dx_b =
  // (-v_y, v_x); minus that for x_a).
  for (const AbsorbingBoundary& bc : dashpots(s)) {
    const double zn = bc.normal_impedance, zt = bc.shear_impedance, dz = zn - zt;
    for (const auto& [a, b] : bc.segments) {
      const Vec2 xa = node_position(s, x, per, a), xb = node_position(s, x, per, b);
      const double m[2] = {xb[1] - xa[1], -(xb[0] - xa[0])};
      const double length = std::hypot(m[0], m[1]);
      const double tangent[2] = {-m[1] / length, m[0] / length};
      constexpr double P[2][2] = {{0.0, 1.0}, {-1.0, 0.0}};
      for (const int node : {a, b}) {
        const Vec2 v = node_velocity(s, x, per, node);
        const double vm = v[0] * m[0] + v[1] * m[1];
        const double dvm[2] = {-v[1], v[0]};
        for (int r = 0; r < 2; ++r) {
          for (int k = 0; k < 2; ++k) {
            const double velocity_term =
                0.5 * ((r == k ? zt * length : 0.0) + dz * m[r] * m[k] / length);
            add(node, r, node, k, velocity_term * kin.v_of_increment);
            const double geometry = 0.5 * (zt * v[r] * tangent[k] +
                                           dz * (m[r] * dvm[k] / length + vm * P[r][k] / length -
                                                 vm * m[r] * tangent[k] / (length * length)));
            add(node, r, b, k, geometry);
            add(node, r, a, k, -geometry);
          }
        }
      }
    }
  }
  if (!wet) return;
  for (const PorePressureBoundary& bc : s.boundaries.pore_pressure_boundaries) {
    for (const auto& [a, b] : bc.segments) {
      const double half = 0.5 * bc.pore_pressure;
      for (const int node : {a, b}) {
        add(node, 2, b, 1, half);
        add(node, 2, a, 1, -half);
        add(node, 3, b, 0, -half);
        add(node, 3, a, 0, half);
      }
    }
  }
}

template void frozen_tangent<TripletSink>(const FrozenStep&, const Eigen::VectorXd&, TripletSink&);
template void frozen_tangent<BlockSink>(const FrozenStep&, const Eigen::VectorXd&, BlockSink&);

void frozen_tangent(const FrozenStep& s, const Eigen::VectorXd& x,
                    std::vector<Eigen::Triplet<double>>& K) {
  K.clear();
  TripletSink sink{K};
  frozen_tangent(s, x, sink);
}

}  // namespace otm
