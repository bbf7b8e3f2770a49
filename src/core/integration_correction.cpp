#include "core/integration_correction.hpp"

#include <algorithm>
#include <cmath>
#include <map>

namespace otm {

std::vector<std::array<int, 2>> boundary_edges(const std::vector<std::array<int, 3>>& triangles) {
  // Each undirected edge with its first orientation and its count; the boundary ones appear once.
  std::map<std::array<int, 2>, std::array<int, 3>> seen;
  for (const auto& t : triangles) {
    for (int k = 0; k < 3; ++k) {
      const int a = t[k], b = t[(k + 1) % 3];
      auto [it, inserted] =
          seen.try_emplace({std::min(a, b), std::max(a, b)}, std::array<int, 3>{a, b, 0});
      ++it->second[2];
    }
  }
  std::vector<std::array<int, 2>> edges;
  for (const auto& [key, value] : seen) {
    if (value[2] == 1) edges.push_back({value[0], value[1]});
  }
  return edges;
}

void boundary_integrals(const Array& x, const Array& y,
                        const std::vector<std::array<int, 2>>& edges, Array& b_x, Array& b_y) {
  b_x.assign(x.size(), 0.0);
  b_y.assign(x.size(), 0.0);
  for (const auto& [a, b] : edges) {  // serial, fixed order
    const double dx = x[b] - x[a], dy = y[b] - y[a];
    for (const int node : {a, b}) {
      b_x[node] += 0.5 * dy;
      b_y[node] -= 0.5 * dx;
    }
  }
}

void integration_correction(const ShapeTable& s, const Array& point_volume, const Nodes& nodes,
                            const std::vector<std::array<int, 2>>& edges, double spacing,
                            IntegrationCorrection& out) {
  boundary_integrals(nodes.x, nodes.y, edges, out.xi_x, out.xi_y);
  out.bound.resize(nodes.count);
  const long nn = static_cast<long>(nodes.count);
  const double limit = kMaxCorrection / spacing;
#pragma omp parallel for schedule(static)
  for (long a = 0; a < nn; ++a) {
    double gx = 0.0, gy = 0.0, w = 0.0;
    for (int k = s.node_offset[a]; k < s.node_offset[a + 1]; ++k) {
      const int e = s.node_entry[k], p = s.node_entry_point[k];
      const double V = point_volume[p];
      gx += V * s.dNdx[e];
      gy += V * s.dNdy[e];
      w += V * s.N[e];
    }
    if (!(w > 0.0)) {
      out.xi_x[a] = out.xi_y[a] = 0.0;
      out.bound[a] = 1.0;
      continue;
    }
    const double x = (out.xi_x[a] - gx) / w, y = (out.xi_y[a] - gy) / w;
    const double r2 = (x * x + y * y) / (limit * limit);
    const double r8 = (r2 * r2) * (r2 * r2);
    const double bound = 1.0 / std::sqrt(std::sqrt(std::sqrt(1.0 + r8)));
    out.xi_x[a] = x * bound;
    out.xi_y[a] = y * bound;
    out.bound[a] = bound;
  }
}

}  // namespace otm
