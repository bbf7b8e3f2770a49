// Node sets for the LME and neighbour-search tests.
#pragma once

#include <vector>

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

}  // namespace otm::test
