// Node sets for the LME and neighbour-search tests, and the shape functions at a point over one.
#pragma once

#include <vector>

#include "core/lme.hpp"

namespace otm::test {

struct NodeSet {
  std::vector<double> x, y;
  int size() const { return static_cast<int>(x.size()); }
};

// nx * ny nodes at spacing h from the origin, row by row.
inline NodeSet grid(int nx, int ny, double h) {
  NodeSet s;
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      s.x.push_back(i * h);
      s.y.push_back(j * h);
    }
  }
  return s;
}

// The LME shape functions at (x, y) over `nodes`; iterations < 0 if they failed.
struct Shape {
  std::vector<double> N, dNdx, dNdy;
  double lambda[2] = {0.0, 0.0};
  int iterations = -1;
};

inline Shape sized_shape(const NodeSet& nodes) {
  Shape s;
  s.N.resize(nodes.x.size());
  s.dNdx.resize(nodes.x.size());
  s.dNdy.resize(nodes.x.size());
  return s;
}

// The isotropic prior, cold or warm-started from warm_start.
inline Shape solve(const NodeSet& nodes, double x, double y, const LmeSettings& settings,
                   const double* warm_start = nullptr) {
  Shape s = sized_shape(nodes);
  if (warm_start) {
    s.lambda[0] = warm_start[0];
    s.lambda[1] = warm_start[1];
  }
  s.iterations = lme_shape_functions(x, y, nodes.x.data(), nodes.y.data(), nodes.size(), settings,
                                     s.lambda, s.N.data(), s.dNdx.data(), s.dNdy.data());
  return s;
}

// The prior of metric b.
inline Shape solve(const NodeSet& nodes, double x, double y, const LmeSettings& settings,
                   const Metric& b) {
  Shape s = sized_shape(nodes);
  s.iterations = lme_shape_functions(x, y, nodes.x.data(), nodes.y.data(), nodes.size(), settings,
                                     b, s.lambda, s.N.data(), s.dNdx.data(), s.dNdy.data());
  return s;
}

}  // namespace otm::test
