// The probes of output.probes (input/README.md): where each probe reads the model, its columns
// of probes.csv, and its values at one time.
#pragma once

#include <string>
#include <vector>

#include "scene/geometry.hpp"
#include "scene/scene.hpp"
#include "solver/model.hpp"

namespace otm {

class Probes {
 public:
  // Resolves every probe of the scene on the model as built from the mesh (before any step).
  Probes(const Scene& scene, const Model& m, const Discretisation& mesh);

  // probes.csv columns after "time": a scalar gives `name`, a vector `name_x`, `name_y`, a
  // tensor `name_xx`, `name_yy`, `name_zz`, `name_xy`.
  const std::vector<std::string>& columns() const { return columns_; }

  // The values of one row at the model's current state, in column order.
  void sample(const Model& m, std::vector<double>& out) const;

 private:
  struct Probe {
    std::string name, field;
    enum class Where { point, node, boundary } where = Where::point;
    std::size_t index = 0;   // point or node
    std::vector<int> nodes;  // boundary nodes for reactions
  };
  std::vector<Probe> probes_;
  std::vector<std::string> columns_;
};

}  // namespace otm
