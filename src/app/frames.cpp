#include "app/frames.hpp"

#include <algorithm>

namespace otm {

namespace {

VtuCompression compression_of(const OutputSpec& output) {
  switch (output.compression) {
    case OutputSpec::Compression::zlib:
      return VtuCompression::zlib;
    case OutputSpec::Compression::none:
      return VtuCompression::none;
    case OutputSpec::Compression::lz4:
      break;
  }
  return VtuCompression::lz4;
}

}  // namespace

Frames::Frames(const std::string& dir, const Discretisation& mesh, const OutputSpec& output,
               std::size_t np, std::size_t nn)
    : every_(output.every),
      interval_(output.interval),
      next_time_(output.interval),
      points_(dir, "points", compression_of(output)),
      nodes_(dir, "nodes", compression_of(output)),
      triangles_(mesh.triangles) {
  for (Array* a : {&dx_, &dy_, &vx_, &vy_, &anisotropy_}) a->assign(np, 0.0);
  for (Array* a : {&excess_, &zero_}) a->assign(std::max(np, nn), 0.0);
}

bool Frames::due(const State& state, bool last) {
  bool frame_due = false;
  if (every_ > 0) {
    frame_due = state.step % every_ == 0;
  } else if (state.time >= next_time_ * (1.0 - 1e-12)) {
    frame_due = true;
    while (next_time_ <= state.time * (1.0 + 1e-12)) next_time_ += interval_;
  }
  return frame_due || last;
}

void Frames::write(const Model& m) {
  const Points& p = m.state.points;
  const Nodes& n = m.state.nodes;
  const std::size_t np = p.count;
  for (std::size_t i = 0; i < np; ++i) {
    dx_[i] = p.x[i] - p.x0[i];
    dy_[i] = p.y[i] - p.y0[i];
    const auto v = point_velocity(m.state, i);
    vx_[i] = v[0];
    vy_[i] = v[1];
    excess_[i] = p.pore_pressure[i] - p.pore_pressure0[i];
    anisotropy_[i] = m.settings.lme.metric == LmeMetric::isotropic
                         ? 1.0
                         : Metric{p.metric_xx[i], p.metric_xy[i], p.metric_yy[i]}.anisotropy();
  }
  const double* z = zero_.data();
  points_.write(
      m.state.time, np, p.x.data(), p.y.data(),
      {{"displacement", {dx_.data(), dy_.data(), z}},
       {"velocity", {vx_.data(), vy_.data(), z}},
       {"effective_stress",
        {p.sxx.data(), p.sxy.data(), z, p.sxy.data(), p.syy.data(), z, z, z, p.szz.data()}},
       {"pore_pressure", {p.pore_pressure.data()}},
       {"excess_pore_pressure", {excess_.data()}},
       {"J", {p.J.data()}},
       {"porosity", {p.porosity.data()}},
       {"volume", {p.volume.data()}},
       {"plastic_strain", {p.plastic_strain.data()}},
       {"cohesion", {p.cohesion.data()}},
       {"preconsolidation", {p.preconsolidation.data()}},
       {"metric_anisotropy", {anisotropy_.data()}}});
  nodes_.write(m.state.time, n.count, n.x.data(), n.y.data(),
               {{"u", {n.ux.data(), n.uy.data(), z}},
                {"w", {n.wx.data(), n.wy.data(), z}},
                {"velocity_u", {n.vx.data(), n.vy.data(), z}},
                {"velocity_w", {n.wvx.data(), n.wvy.data(), z}},
                {"reaction_u", {n.reaction[kUx].data(), n.reaction[kUy].data(), z}},
                {"reaction_w", {n.reaction[kWx].data(), n.reaction[kWy].data(), z}}},
               &triangles_);
}

}  // namespace otm
