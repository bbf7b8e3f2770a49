#include "solver/critical_dt.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

#include "core/reduce.hpp"
#include "physics/mixture.hpp"

namespace otm {

namespace {

// Deterministic pseudo-random start vector in [-1, 1].
double start_value(std::size_t node, int dof) {
  std::uint64_t z = node * 4 + static_cast<std::uint64_t>(dof) + 0x9E3779B97F4A7C15ull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

// y = K x: the linearised internal forces of a nodal field x (u and w parts).
void apply_stiffness(const Model& m, const std::array<Array, 4>& x, std::array<Array, 4>& y,
                     Array& sxx, Array& syy, Array& sxy, Array& sp) {
  const Points& p = m.points;
  const ShapeTable& s = m.shape;
  const long np = static_cast<long>(p.count), nn = static_cast<long>(m.nodes.count);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < np; ++i) {
    const PointGradient g =
        point_gradient(s, i, x[kUx].data(), x[kUy].data(), x[kWx].data(), x[kWy].data());
    const IsotropicTangent c = tangent(m.material, Tensor2{p.Fxx[i], p.Fxy[i], p.Fyx[i], p.Fyy[i]});
    // Dry: no fluid stiffness (the w dofs are not free, see is_free).
    const double Q =
        m.dry ? 0.0 : storage_modulus(p.porosity[i], m.water_bulk_modulus, m.grain_bulk_modulus);
    const double trace = g.xx + g.yy, exy = 0.5 * (g.xy + g.yx);
    const double fluid = Q * (trace + g.div_w);  // -delta p
    const double V = p.volume[i];
    sxx[i] = V * (c.lambda * trace + 2.0 * c.mu * g.xx + fluid);
    syy[i] = V * (c.lambda * trace + 2.0 * c.mu * g.yy + fluid);
    sxy[i] = V * 2.0 * c.mu * exy;
    sp[i] = V * fluid;
  }
#pragma omp parallel for schedule(static)
  for (long a = 0; a < nn; ++a) {
    const NodeGather g = gather_resultants(s, a, sxx.data(), syy.data(), sxy.data(), sp.data());
    y[kUx][a] = g.ux;
    y[kUy][a] = g.uy;
    y[kWx][a] = g.wx;
    y[kWy][a] = g.wy;
  }
}

// A dof that takes part in the eigenproblem; a dry model has no w dofs.
bool is_free(const Model& m, int d, std::size_t a) {
  const Nodes& n = m.nodes;
  if (m.dry && d >= kWx) return false;
  return n.constraint[d][a] != Constraint::prescribed && n.mass_mixture[a] > 0.0;
}

constexpr int kLocalPowerIterations = 20;

// omega_max^2 by `iterations` power iterations on x (warm start; left as the last iterate).
double power_iterations(const Model& m, std::array<Array, 4>& x, int iterations) {
  const Nodes& n = m.nodes;
  const std::size_t nn = n.count, np = m.points.count;
  std::array<Array, 4> y;
  for (auto& v : y) v.assign(nn, 0.0);
  Array sxx(np), syy(np), sxy(np), sp(np);

  // x.M.x with the 2x2 block mass per node and direction, free dofs only.
  auto mass_product = [&](const std::array<Array, 4>& v) {
    return ordered_sum(nn, [&](std::size_t a) {
      double sum = 0.0;
      for (int dir = 0; dir < 2; ++dir) {
        const double u = is_free(m, dir, a) ? v[dir][a] : 0.0;
        const double w = is_free(m, dir + 2, a) ? v[dir + 2][a] : 0.0;
        sum += n.mass_mixture[a] * u * u + 2.0 * n.mass_water[a] * u * w +
               n.mass_water_over_n[a] * w * w;
      }
      return sum;
    });
  };

  const long count = static_cast<long>(nn);
  double omega2 = 0.0;
  for (int it = 0; it < iterations; ++it) {
#pragma omp parallel for schedule(static)
    for (long a = 0; a < count; ++a) {
      for (int d = 0; d < 4; ++d) {
        if (!is_free(m, d, a)) x[d][a] = 0.0;
      }
    }
    const double norm = std::sqrt(mass_product(x));
    if (!(norm > 0.0)) break;
#pragma omp parallel for schedule(static)
    for (long a = 0; a < count; ++a) {
      for (int d = 0; d < 4; ++d) x[d][a] /= norm;
    }
    apply_stiffness(m, x, y, sxx, syy, sxy, sp);
    // Rayleigh quotient x.K.x / x.M.x (x is M-normalised).
    omega2 = ordered_sum(nn, [&](std::size_t a) {
      double sum = 0.0;
      for (int d = 0; d < 4; ++d) {
        if (is_free(m, d, a)) sum += x[d][a] * y[d][a];
      }
      return sum;
    });
    // x <- M^-1 K x, per node and direction.
#pragma omp parallel for schedule(static)
    for (long a = 0; a < count; ++a) {
      for (int dir = 0; dir < 2; ++dir) {
        const bool fu = is_free(m, dir, a), fw = is_free(m, dir + 2, a);
        const double mass = n.mass_mixture[a], mw = n.mass_water[a], mn = n.mass_water_over_n[a];
        const double yu = y[dir][a], yw = y[dir + 2][a];
        double zu = 0.0, zw = 0.0;
        if (fu && fw) {
          const double det = mass * mn - mw * mw;
          zu = (mn * yu - mw * yw) / det;
          zw = (mass * yw - mw * yu) / det;
        } else if (fu) {
          zu = yu / mass;
        } else if (fw) {
          zw = yw / mn;
        }
        x[dir][a] = zu;
        x[dir + 2][a] = zw;
      }
    }
  }
  return omega2;
}

}  // namespace

double CriticalTimeStep::estimate(const Model& m, int iterations, bool seed_at_stiffest_point) {
  const std::size_t nn = m.nodes.count;
  if (vector_[0].size() != nn) {
    for (int d = 0; d < 4; ++d) {
      vector_[d].resize(nn);
      for (std::size_t a = 0; a < nn; ++a) vector_[d][a] = start_value(a, d);
    }
  }
  double omega2 = power_iterations(m, vector_, iterations);

  // A point near the edge of its neighbours' hull (shape_table.hpp, StiffestPoint) can carry a
  // stiff local mode that the warm-started global iteration needs many more iterations to find.
  // A second iteration starts from that point's shape function gradients alone; both Rayleigh
  // quotients are lower bounds of omega_max^2, so the larger is kept.
  const int p = m.shape.stiffest.point;
  if (seed_at_stiffest_point && p >= 0) {
    std::array<Array, 4> x;
    for (auto& v : x) v.assign(nn, 0.0);
    const ShapeTable& s = m.shape;
    for (int e = s.offset[p]; e < s.offset[p + 1]; ++e) {
      const int a = s.node[e];
      x[kUx][a] = s.dNdx[e] + s.dNdy[e];
      x[kUy][a] = s.dNdy[e] - s.dNdx[e];
      x[kWx][a] = s.dNdx[e];
      x[kWy][a] = s.dNdy[e];
    }
    omega2 = std::max(omega2, power_iterations(m, x, kLocalPowerIterations));
  }
  dt_critical_ = omega2 > 0.0 ? 2.0 / std::sqrt(omega2) : 0.0;
  ++estimates_;
  return dt_critical_;
}

}  // namespace otm
