// The solver block: drag, pressure smoothing, integration and the stability guard.
#include "scene/block_readers.hpp"

namespace otm::scene_reader {

SolverSpec parse_solver(const json& j, const Loc& loc) {
  using D = SolverSpec::Drag;
  static const EnumTable<D> kDrag = {{"explicit", D::explicit_},
                                     {"trapezoidal", D::trapezoidal},
                                     {"backward_euler", D::backward_euler}};
  using P = SolverSpec::PressureSmoothing;
  static const EnumTable<P> kSmoothing = {{"none", P::none}, {"nodal", P::nodal}};
  using I = SolverSpec::Integration;
  static const EnumTable<I> kIntegration = {{"point", I::point}, {"consistent", I::consistent}};
  Obj o(j, loc,
        {"drag", "pressure_smoothing", "integration", "energy_growth_limit", "mass_damping"});
  SolverSpec s;
  s.integration = o.enumeration_or("integration", kIntegration, s.integration);
  s.drag = o.enumeration_or("drag", kDrag, s.drag);
  s.pressure_smoothing = o.enumeration_or("pressure_smoothing", kSmoothing, s.pressure_smoothing);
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
