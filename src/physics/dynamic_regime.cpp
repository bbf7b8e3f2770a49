#include "physics/dynamic_regime.hpp"

#include <algorithm>
#include <cmath>

namespace otm {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double zcb_pi1(double hydraulic_conductivity, double water_density, double undrained_modulus,
               double omega, double drainage_length) {
  return hydraulic_conductivity * undrained_modulus /
         (water_density * kStandardGravity * omega * drainage_length * drainage_length);
}

double zcb_pi2(double omega, double drainage_length, double undrained_wave_speed) {
  const double r = omega * drainage_length / undrained_wave_speed;
  return r * r;
}

ZienkiewiczZone zienkiewicz_zone(double pi1, double pi2) {
  if (pi2 >= kZoneThreePi2 && pi1 >= kZoneThreePi1) return ZienkiewiczZone::full_dynamics;
  if (pi2 < kZoneOnePi2 && pi1 * pi2 < kZoneOnePi1Pi2) return ZienkiewiczZone::consolidation;
  return ZienkiewiczZone::u_p_adequate;
}

const char* zone_name(ZienkiewiczZone zone) {
  switch (zone) {
    case ZienkiewiczZone::consolidation:
      return "I (consolidation)";
    case ZienkiewiczZone::u_p_adequate:
      return "II (u-p adequate)";
    case ZienkiewiczZone::full_dynamics:
      return "III (full dynamics needed)";
  }
  return "?";
}

LoadingRate loading_rate(const Scene& scene) {
  LoadingRate rate;
  auto consider = [&](const TimeFunction& f, const std::string& where) {
    double omega = 0.0;
    std::string kind, key = where + ".time_function";
    switch (f.type) {
      case TimeFunction::Type::harmonic:
        omega = 2.0 * kPi * f.frequency;
        kind = "harmonic, omega = 2 pi f";
        key += ".frequency";
        break;
      case TimeFunction::Type::ramp:
      case TimeFunction::Type::half_cosine:
        omega = 1.0 / f.duration;
        kind = "ramp, omega = 1 / duration";
        key += ".duration";
        break;
      case TimeFunction::Type::constant:
        omega = 1.0 / scene.time.end;
        kind = "step, omega = 1 / time.end";
        key = "time.end";
        break;
      case TimeFunction::Type::record: {
        double step = scene.time.end;  // the samples' Nyquist angular frequency pi / dt_min
        for (std::size_t k = 1; k < f.times.size(); ++k)
          step = std::min(step, f.times[k] - f.times[k - 1]);
        omega = kPi / step;
        kind = "record, omega = pi / smallest sample interval";
        key += ".file";
        break;
      }
    }
    if (omega > rate.omega) rate = {omega, where + " (" + kind + ")", key};
  };
  for (std::size_t i = 0; i < scene.loads.size(); ++i)
    consider(scene.loads[i].time_function, "loads." + std::to_string(i));
  for (const auto& [name, bc] : scene.boundaries) {
    static const char* const kDofs[] = {"u_x", "u_y", "w_x", "w_y"};
    for (int d = 0; d < 4; ++d)
      if (bc.dof[d].kind == ComponentBC::Kind::velocity)
        consider(bc.dof[d].time_function, "boundaries." + name + "." + kDofs[d]);
  }
  if (scene.base_acceleration)
    consider(scene.base_acceleration->time_function, "base_acceleration");
  if (rate.omega == 0.0)
    rate = {1.0 / scene.time.end, "no load (omega = 1 / time.end)", "time.end"};
  return rate;
}

DynamicRegime dynamic_regime(const Derived& d, const WaterSpec& water, double omega,
                             double drainage_length) {
  DynamicRegime r;
  r.omega = omega;
  r.drainage_length = drainage_length;
  r.pi1 = zcb_pi1(water.permeability, water.density, d.undrained_modulus, omega, drainage_length);
  r.pi2 = zcb_pi2(omega, drainage_length, d.undrained_wave_speed);
  r.zone = zienkiewicz_zone(r.pi1, r.pi2);
  return r;
}

}  // namespace otm
