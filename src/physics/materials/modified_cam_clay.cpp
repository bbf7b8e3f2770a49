#include "physics/materials/modified_cam_clay.hpp"

#include <algorithm>
#include <cmath>

#include "physics/materials/elastic_state.hpp"

// Return map of reference §7.3 in principal logarithmic strains; the unknowns, the residuals and
// the floor of p'_c are described in the header.

namespace otm {

namespace {

using Vector3 = std::array<double, 3>;
using Matrix3 = std::array<double, 9>;

const double kSqrtSix = std::sqrt(6.0);
const double kSqrtTwoThirds = std::sqrt(2.0 / 3.0);

// Trial state: volumetric and deviatoric parts of the trial elastic log strains.
struct Trial {
  double volumetric;  // eps_v^tr
  Vector3 deviator;   // dev eps^tr
  Vector3 direction;  // dev eps^tr / ||dev eps^tr|| (zero if the trial is isotropic)
  double pressure;    // p'_tr
  double q;           // q_tr = sqrt(6) G ||dev eps^tr||
};

Trial trial_of(const Vector3& strain, const ModifiedCamClay& m) {
  Trial t{};
  t.volumetric = strain[0] + strain[1] + strain[2];
  for (int a = 0; a < 3; ++a) t.deviator[a] = strain[a] - t.volumetric / 3.0;
  const double norm = std::sqrt(t.deviator[0] * t.deviator[0] + t.deviator[1] * t.deviator[1] +
                                t.deviator[2] * t.deviator[2]);
  if (norm > 0.0) {
    for (int a = 0; a < 3; ++a) t.direction[a] = t.deviator[a] / norm;
  }
  t.pressure = m.reference_pressure * std::exp(-t.volumetric / m.kappa_star);
  t.q = kSqrtSix * m.shear_modulus * norm;
  return t;
}

// Residuals and Jacobian of the two Newton equations at (x, u) = (d eps_v^p, ln D).
struct Iterate {
  double pressure, preconsolidation, q, delta_gamma;
  double flow, yield;  // r_flow, r_yield
  double j11, j12, j21, j22;
  double sum_of_squares;  // A = q^2/M^2 + p'^2
};

class ReturnEquations {
 public:
  ReturnEquations(const ModifiedCamClay& m, const Trial& t, double committed_pc, bool hardening)
      : m_(m),
        t_(t),
        committed_pc_(committed_pc),
        inverse_plastic_slope_(hardening ? 1.0 / (m.lambda_star - m.kappa_star) : 0.0),
        multiplier_scale_(m.critical_state_ratio * m.critical_state_ratio /
                          (6.0 * m.shear_modulus)) {}

  double pressure(double x) const { return t_.pressure * std::exp(x / m_.kappa_star); }
  double preconsolidation(double x) const {
    return committed_pc_ * std::exp(-x * inverse_plastic_slope_);
  }

  // Both residuals and their Jacobian at (x, u).
  Iterate at(double x, double u) const {
    const double kappa = m_.kappa_star, M2 = m_.critical_state_ratio * m_.critical_state_ratio;
    Iterate it{};
    it.pressure = pressure(x);
    it.preconsolidation = preconsolidation(x);
    it.q = t_.q * std::exp(-u);
    it.delta_gamma = std::expm1(u) * multiplier_scale_;
    const double P = it.pressure, C = it.preconsolidation;
    it.sum_of_squares = it.q * it.q / M2 + P * P;
    const double A = it.sum_of_squares;
    it.flow = x + it.delta_gamma * (2.0 * P - C);
    it.yield = std::log(A) - std::log(P) - std::log(C);
    it.j11 = 1.0 + it.delta_gamma * (2.0 * P / kappa + C * inverse_plastic_slope_);
    it.j12 = std::exp(u) * multiplier_scale_ * (2.0 * P - C);
    it.j21 = 2.0 * P * P / (kappa * A) - 1.0 / kappa + inverse_plastic_slope_;
    it.j22 = -2.0 * it.q * it.q / (M2 * A);
    return it;
  }

  // d ln(p'/p'_c) / dx.
  double ratio_rate() const { return 1.0 / m_.kappa_star + inverse_plastic_slope_; }
  // The x at which p'(x) = ratio p'_c(x) (ln p' - ln p'_c is linear in x).
  double x_where_pressure_is(double ratio) const {
    return std::log(ratio * committed_pc_ / t_.pressure) / ratio_rate();
  }

  // On the ellipse of x = x_cap - distance (x_cap where p' = p'_c, distance > 0):
  // q = M sqrt(p'(p'_c - p')), with p'_c - p' = -p'_c expm1(-rate distance) free of
  // cancellation near the cap; there the flow residual g(x) = x + d gamma(x) (2 p' - p'_c) with
  // d gamma = (q_tr/q - 1) M^2/(6 G), its slope dg/dx, and u = ln(q_tr / q).
  struct OnEllipse {
    double x, g, slope, u, scale;
  };
  OnEllipse on_ellipse(double x_cap, double distance) const {
    const double kappa = m_.kappa_star, M = m_.critical_state_ratio;
    OnEllipse e{};
    e.x = x_cap - distance;
    const double P = pressure(e.x), C = preconsolidation(e.x);
    const double W = -P * C * std::expm1(-ratio_rate() * distance);
    const double dW = P / kappa * (C - 2.0 * P) - P * C * inverse_plastic_slope_;
    const double q = M * std::sqrt(W);
    const double ratio = t_.q / q;  // q_tr / q
    const double delta_gamma = (ratio - 1.0) * multiplier_scale_;
    const double d_delta_gamma = -multiplier_scale_ * ratio * dW / (2.0 * W);
    e.g = e.x + delta_gamma * (2.0 * P - C);
    e.slope = 1.0 + d_delta_gamma * (2.0 * P - C) +
              delta_gamma * (2.0 * P / kappa + C * inverse_plastic_slope_);
    e.u = std::log(ratio);
    e.scale = std::abs(e.x) + std::abs(delta_gamma) * (2.0 * P + C);
    return e;
  }

  // u of an isotropic trial, whose return ends at the cap p' = p'_c with q = 0.
  double isotropic_u(double x) const {
    return std::log1p(-x / preconsolidation(x) / multiplier_scale_);
  }

  bool converged(const Iterate& it, double x, double tolerance) const {
    const double flow_scale =
        std::abs(x) + it.delta_gamma * (2.0 * it.pressure + it.preconsolidation);
    return std::abs(it.flow) <= tolerance * flow_scale && std::abs(it.yield) <= tolerance;
  }

 private:
  const ModifiedCamClay& m_;
  const Trial& t_;
  double committed_pc_;
  double inverse_plastic_slope_;
  double multiplier_scale_;  // M^2 / (6 G): d gamma = (e^u - 1) M^2 / (6 G)
};

// The bracketed phase stops here and leaves the rest to Newton on both residuals.
constexpr double kBracketedTolerance = 1e-3;
// Beyond the cap the bracket reaches this far towards it: x_cap - x >= e^-30 (x_cap - x_cs).
constexpr double kNearestLogDistance = 30.0;

struct Solution {
  double x = 0.0, u = 0.0;
  Iterate iterate{};
  int iterations = 0;
  bool converged = false;
};

// The return in two phases. First a safeguarded Newton on g(x) (ReturnEquations::on_ellipse)
// in the variable ln(x_cap - x), inside a bracket where g changes sign: with x_cs where
// 2 p' = p'_c, g(x_cs) = x_cs. A trial inside the cap (p'_tr < p'_c,n) has g(0) = d gamma(0)
// (2 p'_tr - p'_c,n) with d gamma(0) > 0, so the root lies between 0 and x_cs (dilating on the
// dry side, compacting on the wet side). Beyond the cap the root lies between x_cs and the cap,
// where g -> +inf; the logarithmic variable resolves roots close to the cap (small q_tr) in a few
// steps. A Newton step that leaves the bracket is replaced by bisection. Then Newton on both
// residuals in (x, u) from there, which keeps full accuracy when the root is closer to the cap
// than x can resolve. Either phase can run out of iterations, and that is reported.
Solution solve(const ReturnEquations& equations, const Trial& t, int max_iterations,
               double tolerance) {
  Solution s;
  const double x_cs = equations.x_where_pressure_is(0.5);
  const double x_cap = equations.x_where_pressure_is(1.0);
  const double cs_distance = std::log(2.0) / equations.ratio_rate();  // x_cap - x_cs
  int iteration = 0;
  if (!(t.q > 0.0)) {  // isotropic trial: the cap, in closed form
    s.x = x_cap;
    s.u = equations.isotropic_u(x_cap);
  } else if (equations.converged(equations.at(0.0, 0.0), 0.0, tolerance)) {
    // On the yield surface to round-off (e.g. a rigid rotation of a yielded state).
    s.x = s.u = 0.0;
  } else {
    // ln(x_cap - x): g >= 0 at near, g <= 0 at far (near < far).
    double near, far, log_distance;
    if (x_cap > 0.0) {
      near = std::log(x_cap - std::max(0.0, x_cs));
      far = std::log(x_cap - std::min(0.0, x_cs));
      log_distance = std::log(x_cap);  // x = 0
    } else {
      far = std::log(cs_distance);
      near = far - kNearestLogDistance;
      log_distance = far;  // x = x_cs
    }
    ReturnEquations::OnEllipse e = equations.on_ellipse(x_cap, std::exp(log_distance));
    const ReturnEquations::OnEllipse nearest = equations.on_ellipse(x_cap, std::exp(near));
    if (x_cap <= 0.0 && nearest.g < 0.0) {
      // Nearer the cap than the bracket resolves (q_tr tiny): start from the isotropic return.
      s.x = x_cap;
      s.u = equations.isotropic_u(x_cap);
    } else {
      for (; iteration < max_iterations; ++iteration) {
        if (std::abs(e.g) <= kBracketedTolerance * e.scale) break;
        if (e.g >= 0.0) {
          near = log_distance;
        } else {
          far = log_distance;
        }
        const double distance = std::exp(log_distance);
        double next = log_distance + e.g / (e.slope * distance);
        if (!(next > near && next < far)) next = 0.5 * (near + far);
        log_distance = next;
        e = equations.on_ellipse(x_cap, std::exp(log_distance));
      }
      s.x = e.x;
      s.u = std::max(0.0, e.u);
    }
  }
  s.iterate = equations.at(s.x, s.u);
  for (;; ++iteration) {
    s.iterations = iteration;
    if (equations.converged(s.iterate, s.x, tolerance)) {
      s.converged = true;
      return s;
    }
    if (iteration >= max_iterations) return s;
    const Iterate& it = s.iterate;
    const double det = it.j11 * it.j22 - it.j12 * it.j21;
    s.x -= (it.j22 * it.flow - it.j12 * it.yield) / det;
    s.u = std::max(0.0, s.u - (-it.j21 * it.flow + it.j11 * it.yield) / det);
    s.iterate = equations.at(s.x, s.u);
  }
}

// d tau_A / d eps^tr_B at a solution of the equations (implicit function theorem on (x, u) as
// functions of eps_v^tr and q_tr).
Matrix3 plastic_tangent(const ModifiedCamClay& m, const Trial& t, const Solution& s) {
  const Iterate& it = s.iterate;
  const double kappa = m.kappa_star, M2 = m.critical_state_ratio * m.critical_state_ratio;
  const double G = m.shear_modulus, P = it.pressure, A = it.sum_of_squares;
  const double shrink = std::exp(-s.u);  // 1 / D
  // Partial derivatives of (r_flow, r_yield) with respect to eps_v^tr and q_tr.
  const double flow_v = -2.0 * it.delta_gamma * P / kappa, flow_q = 0.0;
  const double yield_v = (1.0 - 2.0 * P * P / A) / kappa;
  const double yield_q = 2.0 * it.q * shrink / (M2 * A);
  const double det = it.j11 * it.j22 - it.j12 * it.j21;
  auto solve_column = [&](double r1, double r2, double& dx, double& du) {
    dx = -(it.j22 * r1 - it.j12 * r2) / det;
    du = -(-it.j21 * r1 + it.j11 * r2) / det;
  };
  double dx_v, du_v, dx_q, du_q;
  solve_column(flow_v, yield_v, dx_v, du_v);
  solve_column(flow_q, yield_q, dx_q, du_q);
  const double dq_tr = kSqrtSix * G;  // d q_tr / d eps_B = sqrt(6) G n_B
  Matrix3 C{};
  for (int b = 0; b < 3; ++b) {
    const double nb = t.direction[b];
    const double dP = -P / kappa + P / kappa * (dx_v + dx_q * dq_tr * nb);
    const double dq = shrink * dq_tr * nb - it.q * (du_v + du_q * dq_tr * nb);
    for (int a = 0; a < 3; ++a) {
      const double na = t.direction[a];
      C[3 * a + b] = -dP + kSqrtTwoThirds * na * dq +
                     2.0 * G * shrink * ((a == b ? 1.0 : 0.0) - 1.0 / 3.0 - na * nb);
    }
  }
  return C;
}

CamClayReturn result_of(const Trial& t, const Solution& s) {
  CamClayReturn r;
  const Iterate& it = s.iterate;
  const double shrink = std::exp(-s.u);
  for (int a = 0; a < 3; ++a) {
    r.elastic_strain[a] = (t.volumetric - s.x) / 3.0 + shrink * t.deviator[a];
  }
  r.preconsolidation = it.preconsolidation;
  r.delta_gamma = it.delta_gamma;
  r.delta_volumetric = s.x;
  r.iterations = s.iterations;
  r.converged = s.converged;
  r.branch = CamClayBranch::plastic;
  return r;
}

}  // namespace

double ModifiedCamClay::mean_pressure(const Vector3& tau) {
  return -(tau[0] + tau[1] + tau[2]) / 3.0;
}

double ModifiedCamClay::deviatoric_stress(const Vector3& tau) {
  const double mean = (tau[0] + tau[1] + tau[2]) / 3.0;
  double sum = 0.0;
  for (double t : tau) sum += (t - mean) * (t - mean);
  return std::sqrt(1.5 * sum);
}

double ModifiedCamClay::ellipse_through(double pressure, double q, double critical_state_ratio) {
  const double ratio = q / (critical_state_ratio * pressure);
  return pressure * (1.0 + ratio * ratio);
}

double ModifiedCamClay::default_K0(double critical_state_ratio) {
  return 1.0 - 3.0 * critical_state_ratio / (6.0 + critical_state_ratio);
}

double ModifiedCamClay::yield(const Vector3& tau, double preconsolidation) const {
  const double p = mean_pressure(tau), q = deviatoric_stress(tau);
  return q * q / (critical_state_ratio * critical_state_ratio) + p * (p - preconsolidation);
}

CamClayState ModifiedCamClay::initial_state(double pressure, double preconsolidation) const {
  CamClayState state;
  state.elastic_b = elastic_b_for_stress({-pressure, -pressure, -pressure, 0.0});
  state.preconsolidation = std::max(preconsolidation, minimum_preconsolidation);
  return state;
}

CamClayReturn ModifiedCamClay::return_map(const Vector3& trial_strain,
                                          double preconsolidation) const {
  return return_map_with_tangent(trial_strain, preconsolidation, nullptr);
}

CamClayReturn ModifiedCamClay::return_map_with_tangent(const Vector3& trial_strain,
                                                       double preconsolidation,
                                                       Matrix3* tangent) const {
  const Trial t = trial_of(trial_strain, *this);
  const double committed_pc = std::max(preconsolidation, minimum_preconsolidation);
  const double M2 = critical_state_ratio * critical_state_ratio;
  const double trial_yield = t.q * t.q / M2 + t.pressure * (t.pressure - committed_pc);
  if (trial_yield <= 0.0) {
    CamClayReturn r;
    r.elastic_strain = trial_strain;
    r.preconsolidation = committed_pc;
    for (int a = 0; a < 3; ++a) r.tau[a] = -t.pressure + 2.0 * shear_modulus * t.deviator[a];
    if (tangent) {
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          (*tangent)[3 * a + b] =
              t.pressure / kappa_star + 2.0 * shear_modulus * ((a == b ? 1.0 : 0.0) - 1.0 / 3.0);
    }
    return r;
  }

  Solution s = solve(ReturnEquations(*this, t, committed_pc, true), t, max_iterations, tolerance);
  bool on_floor = false;
  if (s.converged && s.iterate.preconsolidation < minimum_preconsolidation) {
    // Softened past the floor within this step: the step ends with p'_c held at the floor.
    s = solve(ReturnEquations(*this, t, minimum_preconsolidation, false), t, max_iterations,
              tolerance);
    on_floor = true;
  }
  CamClayReturn r = result_of(t, s);
  r.on_floor = on_floor;
  const double shrink = std::exp(-s.u);
  for (int a = 0; a < 3; ++a) {
    r.tau[a] = -s.iterate.pressure + 2.0 * shear_modulus * shrink * t.deviator[a];
  }
  r.delta_shear = 2.0 * s.iterate.delta_gamma * s.iterate.q / M2;
  if (tangent) *tangent = plastic_tangent(*this, t, s);
  return r;
}

CamClayStep ModifiedCamClay::update(const Tensor2& f, CamClayState& state) const {
  const PrincipalStrain trial = principal_strain_of(push_forward_elastic_b(f, state.elastic_b));
  const InPlaneSpectrum& principal = trial.frame;
  CamClayStep step;
  step.principal = return_map(trial.strain, state.preconsolidation);
  const CamClayReturn& r = step.principal;
  step.tau = compose(r.tau[0], r.tau[1], r.tau[2], principal);
  if (!r.converged) return step;
  const Vector3& e = r.elastic_strain;
  state.elastic_b =
      compose(std::exp(2.0 * e[0]), std::exp(2.0 * e[1]), std::exp(2.0 * e[2]), principal);
  state.preconsolidation = r.preconsolidation;
  state.plastic_volumetric_strain += r.delta_volumetric;
  state.plastic_shear_strain += r.delta_shear;
  return step;
}

SymTensor ModifiedCamClay::stress_of(const SymTensor& elastic_b) const {
  const PrincipalStrain e = principal_strain_of(elastic_b);
  const Trial t = trial_of(e.strain, *this);
  Vector3 tau{};
  for (int a = 0; a < 3; ++a) tau[a] = -t.pressure + 2.0 * shear_modulus * t.deviator[a];
  return compose(tau[0], tau[1], tau[2], e.frame);
}

double ModifiedCamClay::stored_energy_of(const SymTensor& elastic_b) const {
  const Trial t = trial_of(principal_strain_of(elastic_b).strain, *this);
  double deviatoric = 0.0;
  for (double d : t.deviator) deviatoric += d * d;
  return kappa_star * t.pressure + shear_modulus * deviatoric;
}

SymTensor ModifiedCamClay::elastic_b_for_stress(const SymTensor& tau) const {
  const InPlaneSpectrum principal = spectrum_of(tau);
  const Vector3 t{principal.value1, principal.value2, tau.zz};
  const double pressure = std::max(mean_pressure(t), minimum_preconsolidation);
  const double volumetric = -kappa_star * std::log(pressure / reference_pressure);
  const double mean = (t[0] + t[1] + t[2]) / 3.0;
  Vector3 b{};
  for (int a = 0; a < 3; ++a) {
    b[a] = std::exp(2.0 * (volumetric / 3.0 + (t[a] - mean) / (2.0 * shear_modulus)));
  }
  return compose(b[0], b[1], b[2], principal);
}

}  // namespace otm
