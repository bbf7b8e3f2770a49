#include "solver/probes.hpp"

#include <limits>

namespace otm {

namespace {

std::size_t nearest(const Array& x, const Array& y, double px, double py) {
  std::size_t best = 0;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double d = (x[i] - px) * (x[i] - px) + (y[i] - py) * (y[i] - py);
    if (d < best_d) best_d = d, best = i;
  }
  return best;
}

bool is_vector(const std::string& field) {
  return field == "displacement" || field == "velocity" || field == "u" || field == "w" ||
         field == "reaction";
}

}  // namespace

Probes::Probes(const Scene& scene, const Model& m, const Discretisation& mesh) {
  for (const ProbeSpec& spec : scene.output.probes) {
    Probe p;
    p.name = spec.name;
    p.field = spec.field;
    if (spec.field == "reaction") {
      p.where = Probe::Where::boundary;
      p.nodes = mesh.boundaries.at(spec.boundary).nodes;
    } else if (spec.field == "u" || spec.field == "w") {
      p.where = Probe::Where::node;
      p.index = nearest(m.nodes.x0, m.nodes.y0, spec.point[0], spec.point[1]);
    } else {
      p.index = nearest(m.points.x0, m.points.y0, spec.point[0], spec.point[1]);
    }
    probes_.push_back(std::move(p));
  }
  for (const Probe& p : probes_) {
    if (p.field == "effective_stress") {
      for (const char* c : {"_xx", "_yy", "_zz", "_xy"}) columns_.push_back(p.name + c);
    } else if (is_vector(p.field)) {
      columns_.push_back(p.name + "_x");
      columns_.push_back(p.name + "_y");
    } else {
      columns_.push_back(p.name);
    }
  }
}

void Probes::sample(const Model& m, std::vector<double>& out) const {
  out.clear();
  const Points& pt = m.points;
  const Nodes& n = m.nodes;
  for (const Probe& p : probes_) {
    const std::size_t i = p.index;
    if (p.field == "pore_pressure") {
      out.push_back(pt.pore_pressure[i]);
    } else if (p.field == "excess_pore_pressure") {
      out.push_back(pt.pore_pressure[i] - pt.pore_pressure0[i]);
    } else if (p.field == "displacement") {
      out.push_back(pt.x[i] - pt.x0[i]);
      out.push_back(pt.y[i] - pt.y0[i]);
    } else if (p.field == "velocity") {
      const auto v = point_velocity(m, i);
      out.push_back(v[0]);
      out.push_back(v[1]);
    } else if (p.field == "effective_stress") {
      for (double s : {pt.sxx[i], pt.syy[i], pt.szz[i], pt.sxy[i]}) out.push_back(s);
    } else if (p.field == "J") {
      out.push_back(pt.J[i]);
    } else if (p.field == "porosity") {
      out.push_back(pt.porosity[i]);
    } else if (p.field == "plastic_strain") {
      out.push_back(pt.plastic_strain[i]);
    } else if (p.field == "u") {
      out.push_back(n.ux[i]);
      out.push_back(n.uy[i]);
    } else if (p.field == "w") {
      out.push_back(n.wx[i]);
      out.push_back(n.wy[i]);
    } else if (p.field == "base_acceleration") {
      out.push_back(base_acceleration_at(m, m.time));
    } else if (p.field == "reaction") {
      double rx = 0.0, ry = 0.0;
      for (int a : p.nodes) {
        rx += n.reaction[kUx][a];
        ry += n.reaction[kUy][a];
      }
      out.push_back(rx);
      out.push_back(ry);
    }
  }
}

}  // namespace otm
