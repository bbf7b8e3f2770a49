#include "app/check_report.hpp"

#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "app/drainage_path.hpp"
#include "app/initial_stress_report.hpp"
#include "app/run.hpp"
#include "app/scheme_advice.hpp"
#include "core/format.hpp"
#include "physics/dynamic_regime.hpp"
#include "scene/derived.hpp"
#include "step/critical_dt.hpp"
#include "step/phases.hpp"

namespace otm {

std::string dynamic_regime_report(const Scene& scene, const Derived& d, double drainage_length) {
  std::ostringstream out;
  char buffer[512];
  out << "Dynamic regime (Zienkiewicz, Chang & Bettess 1980; reference §2.1)\n";
  const LoadingRate rate = loading_rate(scene);
  std::snprintf(buffer, sizeof buffer,
                "  omega: the fastest loading, %s\n"
                "    (2 pi f for a harmonic load, 1 / duration for a ramp or half-cosine,\n"
                "     1 / time.end for a step)\n"
                "  H: the longest drainage path, the largest distance from a node to the nearest\n"
                "    drained boundary (a boundary whose normal w component is free)\n",
                rate.source.c_str());
  out << buffer;
  auto line = [&](const char* label, double value, const char* unit) {
    std::snprintf(buffer, sizeof buffer, "  %-44s %14.6g %s\n", label, value, unit);
    out << buffer;
  };
  line("omega", rate.omega, "rad/s");
  if (!std::isfinite(drainage_length)) {
    out << "  H: no drained boundary (all boundaries impervious): undrained, no zone\n";
    return out.str();
  }
  line("H", drainage_length, "m");
  const DynamicRegime r =
      dynamic_regime(scene.water.permeability, scene.water.density, d.undrained_modulus,
                     d.undrained_wave_speed, rate.omega, drainage_length);
  if (!(rate.omega > 0.0 && std::isfinite(rate.omega) && std::isfinite(r.pi1) &&
        std::isfinite(r.pi2) && std::isfinite(r.pi1 * r.pi2)))
    throw SceneError(scene.file + ": " + rate.key + ": gives omega = " +
                     format("%g rad/s, Pi1 = %g, Pi2 = %g", rate.omega, r.pi1, r.pi2) +
                     "; allowed a loading rate for which omega, Pi1 and Pi2 are finite");
  line("Pi1 = k rho V_c^2 / (rho_w g omega H^2)", r.pi1, "");
  line("Pi2 = omega^2 H^2 / V_c^2", r.pi2, "");
  line("Pi1 Pi2", r.pi1 * r.pi2, "");
  std::snprintf(buffer, sizeof buffer,
                "  zone %s\n"
                "    thresholds: III if Pi2 >= %g and Pi1 >= %g; I if Pi2 < %g and\n"
                "    Pi1 Pi2 < %g; II otherwise\n",
                zone_name(r.zone), kZoneThreePi2, kZoneThreePi1, kZoneOnePi2, kZoneOnePi1Pi2);
  out << buffer;
  return out.str();
}

std::string pore_pressure_report(const Scene& scene, const Derived& d, double spacing, double dt) {
  std::ostringstream out;
  char buffer[512];
  auto line = [&](const char* label, double value, const char* unit) {
    std::snprintf(buffer, sizeof buffer, "  %-44s %14.6g %s\n", label, value, unit);
    out << buffer;
  };
  const double omega = loading_rate(scene).omega;
  const double spacing_pi1 =
      zcb_pi1(scene.water.permeability, scene.water.density, d.undrained_modulus, omega, spacing);
  const UndrainedLimit u =
      undrained_limit(d.storage_modulus, d.constrained_modulus,
                      scene.soil.model == SoilSpec::Model::drucker_prager ||
                          scene.soil.model == SoilSpec::Model::modified_cam_clay,
                      spacing_pi1);
  out << "Pore pressure (docs/method.md \"Check report\")\n";
  line("Q / D", u.storage_ratio, "");
  line("Pi1 at h: k (D + Q) / (rho_w g omega h^2)", u.spacing_pi1, "");
  line("drag number alpha dt", d.drag_rate * dt, "");
  out << "  near the undrained limit: " << (u.near ? "yes" : "no") << "\n";
  out << (u.spacing_pi1 < kUndrainedSpacingPi1
              ? "    Pi1 at h < 1: neighbouring points do not drain within the loading\n"
              : "    Pi1 at h >= 1: neighbouring points drain within the loading\n");
  if (u.storage_ratio >= kUndrainedStorageRatio)
    out << "    Q / D >= 1: the fluid is stiff against the skeleton\n";
  else if (u.plastic)
    out << "    a plastic soil: in plastic flow its tangent is far below Q\n";
  else
    out << "    Q / D < 1 and an elastic soil: the skeleton is stiff against the fluid\n";
  out << "    thresholds: near if Pi1 at h < " << kUndrainedSpacingPi1
      << " and (Q / D >= " << kUndrainedStorageRatio << " or a plastic soil)\n";
  const SolverSpec& solver = scene.solver;
  std::string setting;
  switch (solver.pressure_smoothing) {
    case SolverSpec::PressureSmoothing::none:
      setting = "\"none\" (the point update)";
      break;
    case SolverSpec::PressureSmoothing::nodal:
      setting = "\"nodal\" (the point increments smoothed over the nodes)";
      break;
    case SolverSpec::PressureSmoothing::projection: {
      const double M_f = solver.pressure_fluctuation_modulus * d.shear_modulus;
      const double alpha = projected_fraction(d.storage_modulus, M_f);
      setting = format(
          "\"projection\"\n    (fluctuation modulus %g G, alpha = Q / (Q + M_f) = %.4g%s)",
          solver.pressure_fluctuation_modulus, alpha, M_f > 0.0 ? "" : ": the full projection");
      break;
    }
  }
  out << "  pressure setting: solver.pressure_smoothing = " << setting << "\n";
  const bool volume_smoothing = solver.volume_smoothing == SolverSpec::VolumeSmoothing::nodal;
  out << "  volume setting: solver.volume_smoothing = "
      << (volume_smoothing ? "\"nodal\" (the points' volume changes averaged over the nodes)"
                           : "\"none\"")
      << "\n";
  // A soil whose strength follows its volume needs every point undrained, which the projection
  // does not give (docs/decisions/0021).
  const bool volume_dependent = scene.soil.model == SoilSpec::Model::modified_cam_clay;
  if (u.near && volume_dependent && !volume_smoothing)
    out << "    the point update locks here, and with \"projection\" single points drain into\n"
           "    their neighbours, which a Cam-Clay soil feels; volume_smoothing = \"nodal\"\n"
           "    keeps every point undrained "
           "(docs/decisions/0021-undrained-footing-and-volume-smoothing.md)\n";
  else if (u.near && !volume_smoothing &&
           solver.pressure_smoothing == SolverSpec::PressureSmoothing::none)
    out << "    the point update checkerboards and locks here; \"projection\" stabilises it\n"
           "    (docs/decisions/0014-pore-pressure-stabilisation.md)\n";
  return out.str();
}

std::string check_report(const Scene& scene, bool with_scheme_advice) {
  const Derived d = derive(scene);
  Discretisation mesh;
  Model m = prepare_model(scene, &mesh);
  initialise(m);
  CriticalTimeStep critical;
  const double dt_crit = critical.estimate(m, kFirstPowerIterations);
  if (!(dt_crit > 0.0 && std::isfinite(dt_crit)))
    throw SceneError(scene.file + ": geometry: " + format("%g", dt_crit) +
                     " s is the critical time step of the power iteration; allowed a scene "
                     "whose critical time step is finite and > 0");
  const double dt = scene.time.dt ? *scene.time.dt : scene.time.cfl * dt_crit;
  if (!(scene.time.end / dt <= kMaxSteps))
    throw SceneError(scene.file + ": time.end: " +
                     format("%.15g s is %g steps of %g s (time.cfl x critical dt); allowed at "
                            "most %g steps",
                            scene.time.end, scene.time.end / dt, dt, kMaxSteps));
  const double drainage =
      scene.has_water ? longest_drainage_path(m, mesh) : std::numeric_limits<double>::infinity();
  std::ostringstream out;
  auto line = [&](const char* label, double value, const char* unit) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "  %-44s %14.6g %s\n", label, value, unit);
    out << buffer;
  };
  out << scene.file << ": scene is valid\n";
  out << "Skeleton\n";
  line("Lame lambda", d.lame_lambda, "Pa");
  line("shear modulus G", d.shear_modulus, "Pa");
  line("bulk modulus K", d.bulk_modulus, "Pa");
  line("Poisson ratio", d.poisson_ratio, "");
  line("drained constrained modulus D = lambda + 2G", d.constrained_modulus, "Pa");
  if (scene.has_water) {
    out << "Mixture\n";
    line("storage modulus Q", d.storage_modulus, "Pa");
    line("undrained constrained modulus D + Q", d.undrained_modulus, "Pa");
    line("mixture density rho", d.mixture_density, "kg/m^3");
    line("undrained P-wave speed V_c", d.undrained_wave_speed, "m/s");
    line("shear wave speed", d.shear_wave_speed, "m/s");
    line("Biot fast wave speed (drag-free)", d.biot_fast_speed, "m/s");
    line("Biot slow wave speed (drag-free)", d.biot_slow_speed, "m/s");
    line("consolidation coefficient c_v", d.consolidation_coefficient, "m^2/s");
    line("drag coefficient rho_w g / k", d.drag, "Pa s/m^2");
    line("drag rate alpha", d.drag_rate, "1/s");
    line("fully explicit drag limit 2/alpha", 2.0 / d.drag_rate, "s");
    out << dynamic_regime_report(scene, d, drainage);
  } else {
    out << "Dry skeleton (no \"water\" block): no fluid is modelled, single-phase run\n";
    line("dry density (1 - n) rho_s", d.mixture_density, "kg/m^3");
    line("P-wave speed sqrt(D / rho)", d.undrained_wave_speed, "m/s");
    line("shear wave speed", d.shear_wave_speed, "m/s");
    out << "Dynamic regime (Zienkiewicz zones)\n"
           "  no fluid is modelled: Pi1, Pi2 and the zone do not apply\n";
  }
  out << "Discretisation\n";
  line("nodes", static_cast<double>(m.state.nodes.count), "");
  line("material points", static_cast<double>(m.state.points.count), "");
  line("node spacing h", m.settings.lme.spacing, "m");
  line("LME support radius", m.settings.lme.support_radius(), "m");
  line("mean neighbours per point",
       static_cast<double>(m.state.shape.entries()) / static_cast<double>(m.state.points.count),
       "");
  out << "Time step\n";
  line("critical dt (power iteration)", dt_crit, "s");
  line("h / V_fast", m.settings.lme.spacing / d.biot_fast_speed, "s");
  line("dt used", dt, "s");
  if (scene.has_water) {
    if (!std::isfinite(d.drag_rate * dt))
      throw SceneError(scene.file + ": " + (scene.time.dt ? "time.dt" : "time.end") + ": " +
                       format("alpha dt = %g x %g s is not finite; allowed a time step for "
                              "which it is",
                              d.drag_rate, dt));
    line("alpha dt", d.drag_rate * dt, "");
  }
  line("steps to time.end", std::ceil(scene.time.end / dt), "");
  if (scene.initial_effective_stress) out << initial_stress_report(scene, m, mesh);
  if (scene.has_water) out << pore_pressure_report(scene, d, m.settings.lme.spacing, dt);
  // Last: it advances the model by a few explicit steps to time them.
  if (with_scheme_advice) out << scheme_advice_report(scene, d, m, dt_crit, drainage);
  return out.str();
}

}  // namespace otm
