// The solver block: drag, pressure smoothing or projection, integration and the stability guard.
#include "scene/block_readers.hpp"

namespace otm::scene_reader {

SolverSpec parse_solver(const json& j, const Loc& loc) {
  using D = SolverSpec::Drag;
  static const EnumTable<D> kDrag = {{"explicit", D::explicit_},
                                     {"trapezoidal", D::trapezoidal},
                                     {"backward_euler", D::backward_euler}};
  using P = SolverSpec::PressureSmoothing;
  static const EnumTable<P> kSmoothing = {
      {"none", P::none}, {"nodal", P::nodal}, {"projection", P::projection}};
  using V = SolverSpec::VolumeSmoothing;
  static const EnumTable<V> kVolume = {{"none", V::none}, {"nodal", V::nodal}};
  using I = SolverSpec::Integration;
  static const EnumTable<I> kIntegration = {{"point", I::point}, {"consistent", I::consistent}};
  using S = SolverSpec::Scheme;
  static const EnumTable<S> kScheme = {{"explicit", S::explicit_}, {"implicit", S::implicit}};
  Obj o(j, loc,
        {"drag", "pressure_smoothing", "integration", "energy_growth_limit", "mass_damping",
         "scheme", "newmark_gamma", "newmark_beta", "newton_tolerance",
         "newton_increment_tolerance", "newton_max_iterations", "newton_reuse_ratio",
         "dt_floor_fraction", "pressure_fluctuation_modulus", "volume_smoothing"});
  SolverSpec s;
  s.scheme = o.enumeration_or("scheme", kScheme, s.scheme);
  s.newmark_gamma = o.number_or("newmark_gamma", s.newmark_gamma);
  if (!(s.newmark_gamma >= 0.5 && s.newmark_gamma <= 1.0))
    o.at("newmark_gamma")
        .fail(fmt(s.newmark_gamma) + " is out of range; allowed 0.5 <= newmark_gamma <= 1");
  const double beta_default = 0.25 * (s.newmark_gamma + 0.5) * (s.newmark_gamma + 0.5);
  s.newmark_beta = o.number_or("newmark_beta", beta_default);
  if (!(s.newmark_beta >= 0.5 * s.newmark_gamma && s.newmark_beta <= 1.0))
    o.at("newmark_beta")
        .fail(fmt(s.newmark_beta) +
              " is out of range; allowed newmark_gamma / 2 <= newmark_beta <= 1 (unconditional "
              "stability)");
  s.newton_tolerance = o.number_or("newton_tolerance", s.newton_tolerance);
  if (!(s.newton_tolerance > 0.0 && s.newton_tolerance < 1.0))
    o.at("newton_tolerance")
        .fail(fmt(s.newton_tolerance) + " is out of range; allowed 0 < newton_tolerance < 1");
  s.newton_increment_tolerance =
      o.number_or("newton_increment_tolerance", s.newton_increment_tolerance);
  if (!(s.newton_increment_tolerance > 0.0 && s.newton_increment_tolerance < 1.0))
    o.at("newton_increment_tolerance")
        .fail(fmt(s.newton_increment_tolerance) +
              " is out of range; allowed 0 < newton_increment_tolerance < 1");
  const long iterations =
      o.optional_integer("newton_max_iterations", 1).value_or(s.newton_max_iterations);
  if (iterations > 1000)
    o.at("newton_max_iterations")
        .fail(std::to_string(iterations) +
              " is out of range; allowed 1 <= newton_max_iterations <= 1000");
  s.newton_max_iterations = static_cast<int>(iterations);
  s.newton_reuse_ratio = o.number_or("newton_reuse_ratio", s.newton_reuse_ratio);
  if (!(s.newton_reuse_ratio >= 0.0 && s.newton_reuse_ratio < 1.0))
    o.at("newton_reuse_ratio")
        .fail(fmt(s.newton_reuse_ratio) + " is out of range; allowed 0 <= newton_reuse_ratio < 1");
  s.dt_floor_fraction = o.number_or("dt_floor_fraction", s.dt_floor_fraction);
  if (!(s.dt_floor_fraction > 0.0 && s.dt_floor_fraction <= 1.0))
    o.at("dt_floor_fraction")
        .fail(fmt(s.dt_floor_fraction) + " is out of range; allowed 0 < dt_floor_fraction <= 1");
  s.integration = o.enumeration_or("integration", kIntegration, s.integration);
  s.drag = o.enumeration_or("drag", kDrag, s.drag);
  s.pressure_smoothing = o.enumeration_or("pressure_smoothing", kSmoothing, s.pressure_smoothing);
  s.volume_smoothing = o.enumeration_or("volume_smoothing", kVolume, s.volume_smoothing);
  if (const auto modulus = o.optional_number("pressure_fluctuation_modulus")) {
    const Loc key = o.at("pressure_fluctuation_modulus");
    if (s.pressure_smoothing != SolverSpec::PressureSmoothing::projection)
      key.fail(fmt(*modulus) +
               " is a parameter of pressure_smoothing = \"projection\"; allowed only with it");
    if (!(*modulus >= 0.0 && *modulus <= 1e6))
      key.fail(fmt(*modulus) +
               " is out of range; allowed 0 <= pressure_fluctuation_modulus <= 1e6 (in units of "
               "the shear modulus G; 0: the full projection)");
    s.pressure_fluctuation_modulus = *modulus;
  }
  s.energy_growth_limit = o.number_or("energy_growth_limit", s.energy_growth_limit);
  if (!(s.energy_growth_limit > 1.0))
    o.at("energy_growth_limit")
        .fail(fmt(s.energy_growth_limit) + " is out of range; allowed energy_growth_limit > 1");
  s.mass_damping = o.number_or("mass_damping", s.mass_damping);
  if (!(s.mass_damping >= 0.0))
    o.at("mass_damping")
        .fail(fmt(s.mass_damping) + " is out of range; allowed mass_damping >= 0 (1/s)");
  o.finish();
  return s;
}

}  // namespace otm::scene_reader
