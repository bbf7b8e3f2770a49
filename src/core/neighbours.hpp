// Nodes within a fixed radius of a query point: a uniform cell list (flat CSR bins) or a
// nanoflann kd-tree, both with a skin so that the bins/tree are rebuilt only when some
// node has moved more than skin/2 since the last build.
#pragma once

#include <cstddef>
#include <memory>
#include <vector>

namespace otm {

class NeighbourSearch {
 public:
  enum class Method { cell_list, kd_tree };

  // radius: the search radius [m]; skin: extra margin [m] (> 0).
  NeighbourSearch(Method method, double radius, double skin);
  ~NeighbourSearch();
  NeighbourSearch(NeighbourSearch&&) noexcept;
  NeighbourSearch& operator=(NeighbourSearch&&) noexcept;

  // Call once per step with the current node positions; rebuilds only when needed.
  // Returns true if it rebuilt.
  bool update(const std::vector<double>& node_x, const std::vector<double>& node_y);

  // Clears `out` and writes the ids (ascending) of the nodes within `radius` of (x, y),
  // measured with the positions passed to the last update(). Thread-safe (const).
  void query(double x, double y, std::vector<int>& out) const;

  double radius() const { return radius_; }
  long rebuilds() const { return rebuilds_; }

 private:
  struct Impl;
  Method method_;
  double radius_, skin_;
  long rebuilds_ = 0;
  std::unique_ptr<Impl> impl_;
};

// Reference implementation for tests: all nodes within radius, ascending.
void brute_force_neighbours(const std::vector<double>& node_x, const std::vector<double>& node_y,
                            double x, double y, double radius, std::vector<int>& out);

}  // namespace otm
