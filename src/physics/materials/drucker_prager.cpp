#include "physics/materials/drucker_prager.hpp"

#include <cmath>
#include <limits>

#include "physics/materials/elastic_state.hpp"

// Return map of reference §7.1 (seed slide "Elasto-plastic", Sanavia et al. 2002) in principal
// logarithmic strains, with the cut-off branch documented in the header. All branches work on
// std::array and plain doubles: no allocation, no dynamic Eigen types.

namespace otm {

namespace {

using Vector3 = std::array<double, 3>;
using Matrix3 = std::array<double, 9>;

// sqrt(2/3): converts the sqrt(J2) cone constants of de Souza Neto et al. to the norm form.
const double kSqrtTwoThirds = std::sqrt(2.0 / 3.0);

// Trial state of §7.1 step 2.
struct Trial {
  double volumetric;  // eps_v
  double p;           // K eps_v
  Vector3 s;          // 2 G e
  double s_norm;      // ||s_tr||
  Vector3 n;          // s_tr / ||s_tr|| (zero if s_tr = 0)
};

Trial trial_of(const Vector3& strain, double K, double G) {
  Trial t{};
  t.volumetric = strain[0] + strain[1] + strain[2];
  t.p = K * t.volumetric;
  const double third = t.volumetric / 3.0;
  for (int a = 0; a < 3; ++a) t.s[a] = 2.0 * G * (strain[a] - third);
  t.s_norm = std::sqrt(t.s[0] * t.s[0] + t.s[1] * t.s[1] + t.s[2] * t.s[2]);
  if (t.s_norm > 0.0) {
    for (int a = 0; a < 3; ++a) t.n[a] = t.s[a] / t.s_norm;
  }
  return t;
}

// Newton iterations of the apex and cut-off branches: both scalar equations have a derivative
// that stays within a few percent of its initial value for soil parameters (|H| << K), so a
// handful of iterations reaches round-off; the cap only guards against pathological input.
constexpr int kMaxNewtonIterations = 50;
constexpr double kNewtonTolerance = 1e-15;

}  // namespace

DruckerPrager DruckerPrager::from(const DruckerPragerParameters& parameters) {
  DruckerPrager m;
  m.K = parameters.bulk_modulus;
  m.G = parameters.shear_modulus;
  m.c0 = parameters.cohesion;
  m.H = parameters.hardening;
  m.c_residual = parameters.residual_cohesion;
  const double phi = parameters.friction_angle, psi = parameters.dilatancy_angle;
  switch (parameters.cone) {
    case ConeMatching::outer:
    case ConeMatching::inner: {
      // Outer: triaxial compression corners (3 - sin); inner: triaxial extension (3 + sin).
      const double sign = parameters.cone == ConeMatching::outer ? -1.0 : 1.0;
      m.alpha_F = kSqrtTwoThirds * 2.0 * std::sin(phi) / (3.0 + sign * std::sin(phi));
      m.alpha_Q = kSqrtTwoThirds * 2.0 * std::sin(psi) / (3.0 + sign * std::sin(psi));
      m.beta = kSqrtTwoThirds * 6.0 * std::cos(phi) / (3.0 + sign * std::sin(phi));
      break;
    }
    case ConeMatching::plane_strain: {
      const double tan_phi = std::tan(phi), tan_psi = std::tan(psi);
      const double root_phi = std::sqrt(3.0 + 4.0 * tan_phi * tan_phi);
      m.alpha_F = kSqrtTwoThirds * tan_phi / root_phi;
      m.alpha_Q = kSqrtTwoThirds * tan_psi / std::sqrt(3.0 + 4.0 * tan_psi * tan_psi);
      m.beta = kSqrtTwoThirds * 3.0 / root_phi;
      break;
    }
  }
  return m;
}

double DruckerPrager::yield(const Vector3& tau, double c) const {
  const double p = (tau[0] + tau[1] + tau[2]) / 3.0;
  const double s0 = tau[0] - p, s1 = tau[1] - p, s2 = tau[2] - p;
  return std::sqrt(s0 * s0 + s1 * s1 + s2 * s2) + 3.0 * alpha_F * p - beta * c;
}

double DruckerPrager::apex_pressure(double c) const {
  return alpha_F > 0.0 ? beta * c / (3.0 * alpha_F) : std::numeric_limits<double>::infinity();
}

double DruckerPrager::apex_limit_pressure(double trial_deviator_norm, double c) const {
  if (!(alpha_F > 0.0)) return std::numeric_limits<double>::infinity();
  const double gamma1 = trial_deviator_norm / (2.0 * G);
  return 3.0 * alpha_Q * K * gamma1 +
         beta / (3.0 * alpha_F) * (c + H * std::sqrt(1.0 + 3.0 * alpha_Q * alpha_Q) * gamma1);
}

PrincipalReturn DruckerPrager::return_map_with_tangent(const Vector3& trial_strain, double cohesion,
                                                       Matrix3* tangent) const {
  PrincipalReturn r = linear_return(trial_strain, cohesion, tangent);
  if (H < 0.0 && r.cohesion < c_residual) {
    // The step ends on the residual floor: c_{k+1} = c_r, no hardening term in the return.
    DruckerPrager floored = *this;
    floored.H = 0.0;
    r = floored.linear_return(trial_strain, c_residual, tangent);
  }
  return r;
}

PrincipalReturn DruckerPrager::linear_return(const Vector3& trial_strain, double cohesion,
                                             Matrix3* tangent) const {
  const Trial t = trial_of(trial_strain, K, G);
  PrincipalReturn r;
  r.cohesion = cohesion;
  r.elastic_strain = trial_strain;
  for (int a = 0; a < 3; ++a) r.tau[a] = t.p + t.s[a];

  // §7.1 step 3: trial yield check.
  const double trial_yield = t.s_norm + 3.0 * alpha_F * t.p - beta * cohesion;
  if (trial_yield <= 0.0) {
    if (tangent) {
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          (*tangent)[3 * a + b] = K + 2.0 * G * ((a == b ? 1.0 : 0.0) - 1.0 / 3.0);
    }
    return r;
  }

  const double flow_norm = std::sqrt(1.0 + 3.0 * alpha_Q * alpha_Q);  // ||n + alpha_Q I||
  // §7.1 steps 4-5: the branch is p_tr against p_lim (equivalently 2 G dgamma <= ||s_tr||).
  if (t.p <= apex_limit_pressure(t.s_norm, cohesion)) {
    const double c1 = 9.0 * alpha_F * alpha_Q * K + 2.0 * G + beta * H * flow_norm;
    const double dgamma = trial_yield / c1;
    const double p = t.p - 3.0 * K * alpha_Q * dgamma;
    const double scale = 1.0 - 2.0 * G * dgamma / t.s_norm;
    for (int a = 0; a < 3; ++a) {
      r.tau[a] = p + scale * t.s[a];
      r.elastic_strain[a] = trial_strain[a] - dgamma * (t.n[a] + alpha_Q);
    }
    r.delta_gamma = dgamma;
    r.delta_plastic_strain = flow_norm * dgamma;
    r.cohesion = cohesion + H * r.delta_plastic_strain;
    r.mode = ReturnMode::classical;
    if (tangent) {
      // Seed slide c^ep (principal block), derived again in §7.1.
      const double a_iso = K * (1.0 - 9.0 * alpha_Q * alpha_F * K / c1);
      const double a_dev = 2.0 * G * scale;
      const double a_in = 6.0 * alpha_Q * K * G / c1;  // I (x) n
      const double a_ni = 6.0 * alpha_F * K * G / c1;  // n (x) I
      const double a_nn = 4.0 * G * G * (1.0 / c1 - dgamma / t.s_norm);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b)
          (*tangent)[3 * a + b] = a_iso + a_dev * ((a == b ? 1.0 : 0.0) - 1.0 / 3.0) -
                                  a_in * t.n[b] - a_ni * t.n[a] - a_nn * t.n[a] * t.n[b];
    }
    return r;
  }

  // Beyond p_lim the deviator vanishes: dgamma1 = ||s_tr|| / (2 G).
  const double gamma1 = t.s_norm / (2.0 * G);
  const double apex_factor = beta / (3.0 * alpha_F);  // p at the apex per unit cohesion
  const double pressure_scale = std::abs(t.p) + std::abs(apex_factor * cohesion);
  r.delta_gamma1 = gamma1;

  if (alpha_Q > 0.0) {
    // §7.1 step 6: Newton on dgamma2 for Phi^ap = (beta/3 alpha_F)(c_k + H R) - p_tr
    // + 3 K alpha_Q dgamma_T, starting from dgamma2 = 0 where Phi^ap = p_lim - p_tr < 0.
    double gamma2 = 0.0;
    for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
      const double gammaT = gamma1 + gamma2;
      const double R = std::sqrt(gamma1 * gamma1 + 3.0 * alpha_Q * alpha_Q * gammaT * gammaT);
      const double residual = apex_factor * (cohesion + H * R) - t.p + 3.0 * K * alpha_Q * gammaT;
      const double dR = R > 0.0 ? 3.0 * alpha_Q * alpha_Q * gammaT / R : std::sqrt(3.0) * alpha_Q;
      const double slope = apex_factor * H * dR + 3.0 * K * alpha_Q;
      const double step = residual / slope;
      gamma2 -= step;
      if (std::abs(residual) <= kNewtonTolerance * pressure_scale ||
          std::abs(step) <= kNewtonTolerance * (gamma1 + std::abs(gamma2)))
        break;
    }
    const double gammaT = gamma1 + gamma2;
    const double R = std::sqrt(gamma1 * gamma1 + 3.0 * alpha_Q * alpha_Q * gammaT * gammaT);
    const double p = t.p - 3.0 * K * alpha_Q * gammaT;
    for (int a = 0; a < 3; ++a) {
      r.tau[a] = p;
      r.elastic_strain[a] = p / (3.0 * K);
    }
    r.delta_gamma = gamma2;
    r.delta_plastic_strain = R;
    r.cohesion = cohesion + H * R;
    r.mode = ReturnMode::apex;
    if (tangent) {
      // Apex tangent of the seed slide with the corrected c2 (3 alpha_F K R, §7.1):
      // C = K c2 I (x) I + K c2 / (2 alpha_Q G dgamma_T) I (x) s_tr.
      const double c2 =
          alpha_Q * beta * H * gammaT / (3.0 * alpha_F * K * R + alpha_Q * beta * H * gammaT);
      const double a_s = K * c2 / (2.0 * alpha_Q * G * gammaT);
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) (*tangent)[3 * a + b] = K * c2 + a_s * t.s[b];
    }
    return r;
  }

  // Cut-off (alpha_Q <= 0, see the header): s = 0 and p on the apex of the updated cone,
  // p = (beta/3 alpha_F)(c_k + H R), R = sqrt(dgamma1^2 + (p_tr - p)^2 / (3 K^2)).
  // Newton on p from the apex of c_k + H dgamma1; g'(p) = 1 + O(|H| / K).
  auto R_of = [&](double p) {
    const double volumetric = (t.p - p) / K;
    return std::sqrt(gamma1 * gamma1 + volumetric * volumetric / 3.0);
  };
  double p = apex_factor * (cohesion + H * gamma1);
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    const double R = R_of(p);
    const double residual = p - apex_factor * (cohesion + H * R);
    const double dR_dp = R > 0.0 ? -(t.p - p) / (3.0 * K * K * R) : 0.0;
    const double step = residual / (1.0 - apex_factor * H * dR_dp);
    p -= step;
    if (std::abs(step) <= kNewtonTolerance * pressure_scale) break;
  }
  const double R = R_of(p);
  for (int a = 0; a < 3; ++a) {
    r.tau[a] = p;
    r.elastic_strain[a] = p / (3.0 * K);
  }
  r.delta_gamma = 0.0;
  r.delta_plastic_strain = R;
  r.cohesion = cohesion + H * R;
  r.mode = ReturnMode::cutoff;
  if (tangent) {
    // Implicit derivative of g(p; eps) = 0: dp/deps_B = a H dR/deps_B / (1 - a H dR/dp), with
    // dR/deps_B = (dgamma1 n_B + (p_tr - p)/(3 K)) / R and dR/dp = -(p_tr - p) / (3 K^2 R).
    Vector3 dp{};
    if (R > 0.0) {
      const double dR_dp = -(t.p - p) / (3.0 * K * K * R);
      const double factor = apex_factor * H / (1.0 - apex_factor * H * dR_dp);
      for (int b = 0; b < 3; ++b) dp[b] = factor * (gamma1 * t.n[b] + (t.p - p) / (3.0 * K)) / R;
    }
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) (*tangent)[3 * a + b] = dp[b];
  }
  return r;
}

PrincipalReturn DruckerPrager::return_map(const Vector3& trial_strain, double cohesion) const {
  return return_map_with_tangent(trial_strain, cohesion, nullptr);
}

Matrix3 DruckerPrager::principal_tangent(const Vector3& trial_strain, double cohesion) const {
  Matrix3 tangent{};
  return_map_with_tangent(trial_strain, cohesion, &tangent);
  return tangent;
}

SymTensor DruckerPrager::update(const Tensor2& f, PlasticState& state, ReturnMode* mode) const {
  // b^e_tr = f b^e_k f^T
  const PrincipalStrain trial = principal_strain_of(push_forward_elastic_b(f, state.elastic_b));
  const InPlaneSpectrum& principal = trial.frame;
  const PrincipalReturn r = return_map(trial.strain, state.cohesion);
  const Vector3& e = r.elastic_strain;
  state.elastic_b =
      compose(std::exp(2.0 * e[0]), std::exp(2.0 * e[1]), std::exp(2.0 * e[2]), principal);
  state.cohesion = r.cohesion;
  state.plastic_strain += r.delta_plastic_strain;
  if (mode) *mode = r.mode;
  return compose(r.tau[0], r.tau[1], r.tau[2], principal);
}

SymTensor DruckerPrager::elastic_b_for_stress(const SymTensor& tau) const {
  const InPlaneSpectrum principal = spectrum_of(tau);
  const Vector3 t{principal.value1, principal.value2, tau.zz};
  const double p = (t[0] + t[1] + t[2]) / 3.0;
  Vector3 b{};
  for (int a = 0; a < 3; ++a) b[a] = std::exp(2.0 * (p / (3.0 * K) + (t[a] - p) / (2.0 * G)));
  return compose(b[0], b[1], b[2], principal);
}

SymTensor DruckerPrager::stress_of(const SymTensor& elastic_b) const {
  const PrincipalStrain e = principal_strain_of(elastic_b);
  const Trial t = trial_of(e.strain, K, G);
  return compose(t.p + t.s[0], t.p + t.s[1], t.p + t.s[2], e.frame);
}

double DruckerPrager::stored_energy_of(const SymTensor& elastic_b) const {
  const PrincipalStrain e = principal_strain_of(elastic_b);
  const double volumetric = e.strain[0] + e.strain[1] + e.strain[2];
  double deviatoric = 0.0;
  for (int a = 0; a < 3; ++a) {
    const double d = e.strain[a] - volumetric / 3.0;
    deviatoric += d * d;
  }
  return 0.5 * K * volumetric * volumetric + G * deviatoric;
}

}  // namespace otm
