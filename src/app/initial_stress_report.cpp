#include "app/initial_stress_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <vector>

#include "step/phases.hpp"

namespace otm {

namespace {

std::string pair_text(double a, double b) {
  char buffer[96];
  std::snprintf(buffer, sizeof buffer, "[%.6g, %.6g]", a, b);
  return buffer;
}

// The traction a boundary's loads apply at t = 0 [Pa].
std::array<double, 2> applied_traction(const Scene& scene, const std::string& boundary) {
  std::array<double, 2> t{0.0, 0.0};
  for (const LoadSpec& load : scene.loads) {
    if (load.boundary != boundary) continue;
    const double scale = load.time_function(0.0);
    t[0] += scale * load.traction[0];
    t[1] += scale * load.traction[1];
  }
  return t;
}

bool is_tied(const Scene& scene, const std::string& boundary) {
  for (const auto& pair : scene.tied)
    if (pair[0] == boundary || pair[1] == boundary) return true;
  return false;
}

}  // namespace

std::string initial_stress_report(const Scene& scene, Model& m, const Discretisation& mesh) {
  const std::array<double, 3>& s = *scene.initial_effective_stress;
  const double p0 = scene.initial_pore_pressure;
  const double total_xx = s[0] - p0, total_yy = s[1] - p0;
  std::ostringstream out;
  out << "Initial stress (initial.effective_stress)\n";
  char buffer[256];
  std::snprintf(buffer, sizeof buffer,
                "  total stress sigma' - p0 I (xx, yy, zz)      [%.6g, %.6g, %.6g] Pa\n", total_xx,
                total_yy, s[2] - p0);
  out << buffer;

  // The nodal forces of the first step at t = 0 with nothing moved: internal, body and
  // boundary forces; at a free component of a node outside the tied pairs the body would start
  // to move under them.
  const Nodes saved = m.state.nodes;
  accelerations(m, 0.0, 1e-12);
  const Nodes n = m.state.nodes;
  m.state.nodes = saved;
  std::vector<char> tied(n.count, 0);
  for (const auto& [a, b] : m.boundaries.tied_pairs) tied[a] = tied[b] = 1;
  double largest = 0.0, largest_internal = 0.0;
  std::size_t at = 0;
  for (std::size_t a = 0; a < n.count; ++a) {
    for (int d = 0; d < 2; ++d) {
      largest_internal =
          std::max(largest_internal, std::abs(n.force[d][a] - n.external_force[d][a]));
      if (m.boundaries.prescribed(d, a) || tied[a]) continue;
      if (std::abs(n.force[d][a]) > largest) {
        largest = std::abs(n.force[d][a]);
        at = a;
      }
    }
  }
  std::snprintf(buffer, sizeof buffer,
                "  largest out-of-balance nodal force at t = 0  %.6g N at node (%.6g, %.6g), "
                "%.3g of the largest internal nodal force\n",
                largest, n.x[at], n.y[at],
                largest_internal > 0.0 ? largest / largest_internal : 0.0);
  out << buffer;

  // Each boundary with a free component: the traction sigma n its loads must apply.
  const double tolerance = 1e-9 * std::max({std::abs(total_xx), std::abs(total_yy), 1.0});
  int unbalanced = 0;
  for (const auto& [name, boundary] : mesh.boundaries) {
    if (is_tied(scene, name)) continue;
    const auto spec = scene.boundaries.find(name);
    std::array<bool, 2> free{true, true};
    if (spec != scene.boundaries.end())
      for (int d = 0; d < 2; ++d) free[d] = spec->second.dof[d].kind == ComponentBC::Kind::free;
    if (!free[0] && !free[1]) continue;
    const std::array<double, 2> applied = applied_traction(scene, name);
    double worst = 0.0;
    std::array<double, 2> needed{0.0, 0.0}, normal{0.0, 0.0};
    for (const auto& [a, b] : boundary.segments) {
      const double dx = mesh.node_x[b] - mesh.node_x[a], dy = mesh.node_y[b] - mesh.node_y[a];
      const double length = std::hypot(dx, dy);
      if (!(length > 0.0)) continue;
      const std::array<double, 2> nrm{dy / length + 0.0, -dx / length + 0.0};  // no -0
      const std::array<double, 2> t{total_xx * nrm[0] + 0.0, total_yy * nrm[1] + 0.0};
      double miss = 0.0;
      for (int d = 0; d < 2; ++d)
        if (free[d]) miss = std::max(miss, std::abs(t[d] - applied[d]));
      if (miss > worst) {
        worst = miss;
        needed = t;
        normal = nrm;
      }
    }
    if (worst <= tolerance) continue;
    ++unbalanced;
    out << "  boundary \"" << name << "\" does not balance it: free "
        << (free[0] && free[1] ? "u_x and u_y"
            : free[0]          ? "u_x"
                               : "u_y")
        << ", its loads apply " << pair_text(applied[0], applied[1])
        << " Pa at t = 0; it needs the traction sigma n = " << pair_text(needed[0], needed[1])
        << " Pa (n = " << pair_text(normal[0], normal[1]) << ")\n";
  }
  if (unbalanced == 0) out << "  every free boundary's loads balance the initial stress at t = 0\n";
  return out.str();
}

}  // namespace otm
