// Flat CSR table of LME shape functions, point -> node, rebuilt every step, and its
// transpose node -> entries for a race-free, fixed-order gather onto the nodes.
#pragma once

#include <vector>

namespace otm {

// The point with the largest tr J^-1 (see ShapeTable::stiffest), -1 if none.
struct StiffestPoint {
  double inverse_metric_trace = 0.0;  // [1/m^2]
  int point = -1;

  // Keeps the larger value; the lower point among equals, so the result is thread-independent.
  void note(int p, double value) {
    if (value > inverse_metric_trace || (value == inverse_metric_trace && p < point)) {
      inverse_metric_trace = value;
      point = p;
    }
  }
};

struct ShapeTable {
  // Point p owns entries [offset[p], offset[p+1]); node ids ascending within a point.
  std::vector<int> offset;
  std::vector<int> node;
  std::vector<double> N, dNdx, dNdy;

  // Node a owns transpose entries [node_offset[a], node_offset[a+1]); each names an
  // entry of the table above and its point, in ascending point order.
  std::vector<int> node_offset;
  std::vector<int> node_entry;
  std::vector<int> node_entry_point;

  // The previous build's point -> node connectivity (offset, node), kept for the reconnect
  // fallback of compute_shape_table, and the points of the last build that used it.
  std::vector<int> previous_offset;
  std::vector<int> previous_node;
  std::vector<int> fallback_points;
  // The previous build's values during a build that reuses shape functions (scratch between
  // builds, not state: a build swaps the current values in).
  std::vector<double> previous_N, previous_dNdx, previous_dNdy;
  long reused_points = 0;  // points of the last build that kept their shape functions

  // The largest tr J^-1 over the points, J = sum_a N_a (x - x_a) (x) (x - x_a) the LME
  // covariance, and its point. |grad N_a|^2 / N_a sums to tr J^-1, so (C / rho) tr J^-1 bounds
  // the point's share of omega_max^2 (C the largest elastic modulus): it grows as a point nears
  // the edge of its neighbours' hull, and the solver shrinks dt with it between estimates.
  StiffestPoint stiffest;

  std::size_t points() const { return offset.empty() ? 0 : offset.size() - 1; }
  std::size_t entries() const { return node.size(); }

  // Fills node_offset / node_entry / node_entry_point from offset and node.
  void build_transpose(std::size_t node_count);
};

// Gradient of a nodal vector field u and divergence of a nodal vector field w at point p:
// grad u = sum u_a (x) grad N_a, div w = sum w_a . grad N_a.
struct PointGradient {
  double xx = 0.0, xy = 0.0, yx = 0.0, yy = 0.0;  // d u_i / d x_j
  double div_w = 0.0;
};

// grad u and div w at point p; WithWater = false (dry single-phase runs) skips div w.
template <bool WithWater>
inline PointGradient point_gradient_of(const ShapeTable& s, std::size_t p, const double* ux,
                                       const double* uy, const double* wx, const double* wy) {
  PointGradient g;
  for (int e = s.offset[p]; e < s.offset[p + 1]; ++e) {
    const int a = s.node[e];
    const double nx = s.dNdx[e], ny = s.dNdy[e];
    g.xx += ux[a] * nx;
    g.xy += ux[a] * ny;
    g.yx += uy[a] * nx;
    g.yy += uy[a] * ny;
    if constexpr (WithWater) g.div_w += wx[a] * nx + wy[a] * ny;
  }
  return g;
}

inline PointGradient point_gradient(const ShapeTable& s, std::size_t p, const double* ux,
                                    const double* uy, const double* wx, const double* wy) {
  return point_gradient_of<true>(s, p, ux, uy, wx, wy);
}

// grad u alone (dry single-phase runs: no w field).
inline PointGradient point_gradient_u(const ShapeTable& s, std::size_t p, const double* ux,
                                      const double* uy) {
  return point_gradient_of<false>(s, p, ux, uy, nullptr, nullptr);
}

// Gather at node a of point resultants S (symmetric, per point: xx, yy, xy) and P (scalar)
// through the transpose, in ascending point order:
// u = sum S grad N_a (the 2D divergence form), w = sum P grad N_a.
struct NodeGather {
  double ux = 0.0, uy = 0.0, wx = 0.0, wy = 0.0;
};

// With Corrected, the corrected test-function gradients grad N_a + xi_a N_a
// (core/integration_correction.hpp): adds (sum N S) xi_a and (sum N P) xi_a.
template <bool WithWater, bool Corrected = false>
inline NodeGather gather_of(const ShapeTable& s, std::size_t a, const double* sxx,
                            const double* syy, const double* sxy, const double* p,
                            double xi_x = 0.0, double xi_y = 0.0) {
  NodeGather g;
  double nsxx = 0.0, nsyy = 0.0, nsxy = 0.0, np = 0.0;
  for (int k = s.node_offset[a]; k < s.node_offset[a + 1]; ++k) {
    const int e = s.node_entry[k], i = s.node_entry_point[k];
    const double nx = s.dNdx[e], ny = s.dNdy[e];
    g.ux += sxx[i] * nx + sxy[i] * ny;
    g.uy += sxy[i] * nx + syy[i] * ny;
    if constexpr (WithWater) {
      g.wx += p[i] * nx;
      g.wy += p[i] * ny;
    }
    if constexpr (Corrected) {
      const double n = s.N[e];
      nsxx += n * sxx[i];
      nsyy += n * syy[i];
      nsxy += n * sxy[i];
      if constexpr (WithWater) np += n * p[i];
    }
  }
  if constexpr (Corrected) {
    g.ux += nsxx * xi_x + nsxy * xi_y;
    g.uy += nsxy * xi_x + nsyy * xi_y;
    if constexpr (WithWater) {
      g.wx += np * xi_x;
      g.wy += np * xi_y;
    }
  }
  return g;
}

inline NodeGather gather_resultants(const ShapeTable& s, std::size_t a, const double* sxx,
                                    const double* syy, const double* sxy, const double* p) {
  return gather_of<true>(s, a, sxx, syy, sxy, p);
}

// The nodal average of a point field at node a, sum_p N_a(x_p) weighted_p / sum_p N_a(x_p)
// weight_p with weighted_p = weight_p f_p, gathered over the transpose in point order; 0 where
// no point weighs.
inline double nodal_average_of(const ShapeTable& s, std::size_t a, const double* weighted,
                               const double* weight) {
  double sum = 0.0, total = 0.0;
  for (int k = s.node_offset[a]; k < s.node_offset[a + 1]; ++k) {
    const int e = s.node_entry[k], i = s.node_entry_point[k];
    sum += s.N[e] * weighted[i];
    total += s.N[e] * weight[i];
  }
  return total > 0.0 ? sum / total : 0.0;
}

// sum_a N_a(x_p) value_a at point p.
inline double interpolate_at(const ShapeTable& s, std::size_t p, const double* node_value) {
  double sum = 0.0;
  for (int e = s.offset[p]; e < s.offset[p + 1]; ++e) sum += s.N[e] * node_value[s.node[e]];
  return sum;
}

}  // namespace otm
