// The initial_state block (the geostatic stage and its settling) and the initial effective
// stress of the initial block.
#include <algorithm>
#include <cmath>

#include "physics/materials/modified_cam_clay.hpp"
#include "physics/mixture.hpp"
#include "scene/block_readers.hpp"

namespace otm::scene_reader {

namespace {

bool is_state_based(SoilSpec::Model model) {
  return model == SoilSpec::Model::hencky || model == SoilSpec::Model::drucker_prager ||
         model == SoilSpec::Model::modified_cam_clay;
}

}  // namespace

std::array<double, 3> parse_initial_effective_stress(const json& j, const Loc& loc,
                                                     SoilSpec::Model model) {
  if (!j.is_array() || j.size() != 3) {
    if (j.is_array())
      loc.fail(j, "has " + std::to_string(j.size()) + " entries; expected [sxx, syy, szz]");
    wrong_type(j, loc, "an array [sxx, syy, szz] (Pa)");
  }
  if (!is_state_based(model))
    loc.fail(j,
             "needs a state-based soil model (the stress is held by the elastic state b^e); "
             "soil.model \"neo_hookean_compaction\" and \"hencky_cauchy\" are total models; "
             "allowed soil.model \"hencky\", \"drucker_prager\" or \"modified_cam_clay\"");
  return {to_number(j[0], loc / 0), to_number(j[1], loc / 1), to_number(j[2], loc / 2)};
}

namespace {

// Modified Cam-Clay with the geostatic stage: the K0 stress at the body's base (the largest, as
// sigma'_v grows with depth and the ratio q / p' is the same at every point) sets p'_ref and
// the check's moduli; a uniform p'_c0 must hold it inside the yield surface.
void check_cam_clay_geostatic(Scene& s, const Body& body, const Loc& soil_loc,
                              const Loc& state_loc) {
  SoilSpec& soil = s.soil;
  if (!body.known)
    (state_loc / "type")
        .fail(
            "\"geostatic\" with soil.model \"modified_cam_clay\" needs the body's outline "
            "(the K0 stress at its base sets p'_ref); geometry.type \"mesh_file\" does not give "
            "it; allowed geometry.type \"rectangle\", \"polygon\" or \"embankment\"");
  double bottom = body.outline[0][1], top = bottom;
  for (const Point& v : body.outline) {
    bottom = std::min(bottom, v[1]);
    top = std::max(top, v[1]);
  }
  const double g = -s.gravity[1], rho_w = s.water.density;
  const double rho = mixture_density(soil.porosity, rho_w, soil.solid_density);
  const double submerged = std::max(0.0, std::min(top, s.geostatic->water_table) - bottom);
  const double vertical = rho * g * (top - bottom) - rho_w * g * submerged;
  const double K0 =
      s.geostatic->K0 ? *s.geostatic->K0 : ModifiedCamClay::default_K0(soil.critical_state_ratio);
  const double pressure = (1.0 + 2.0 * K0) * vertical / 3.0;
  const double q = std::abs(1.0 - K0) * vertical;
  const double ellipse = ModifiedCamClay::ellipse_through(pressure, q, soil.critical_state_ratio);
  if (soil.overconsolidation_ratio) {
    soil.reference_pressure = *soil.overconsolidation_ratio * ellipse;
  } else if (ellipse > soil.preconsolidation_pressure * (1.0 + 1e-12)) {
    (soil_loc / "preconsolidation_pressure")
        .fail(fmt(soil.preconsolidation_pressure) +
              " Pa is below the p'_c of the ellipse through the geostatic K0 stress at the "
              "body's base (y = " +
              fmt(bottom) + " m: sigma'_v = " + fmt(vertical) + " Pa, p' = " + fmt(pressure) +
              " Pa, q = " + fmt(q) + " Pa, K0 = " + fmt(K0) +
              "); allowed preconsolidation_pressure >= " + fmt(ellipse) +
              " Pa, or overconsolidation_ratio >= 1");
  }
  s.soil.lame_lambda = pressure / soil.kappa_star - 2.0 * soil.shear_modulus / 3.0;
}

}  // namespace

void check_cam_clay_start(Scene& s, const Body& body, const Loc& stress_loc, const Loc& soil_loc,
                          const Loc& state_loc) {
  if (s.geostatic) return check_cam_clay_geostatic(s, body, soil_loc, state_loc);
  SoilSpec& soil = s.soil;
  if (!s.initial_effective_stress)
    stress_loc.fail(
        "missing required key for soil.model \"modified_cam_clay\" (its elastic law p' = p'_ref "
        "exp(-eps_v^e / kappa*) has no stress-free state); allowed [sxx, syy, szz] (Pa) with a "
        "compressive mean stress inside the yield surface, or initial_state type \"geostatic\"");
  const std::array<double, 3>& t = *s.initial_effective_stress;
  const std::string given = "[" + fmt(t[0]) + ", " + fmt(t[1]) + ", " + fmt(t[2]) + "]";
  const double pressure = ModifiedCamClay::mean_pressure(t);
  if (!(pressure > 0.0))
    stress_loc.fail(given + " has mean effective stress p' = " + fmt(pressure) +
                    " Pa; allowed a compressive mean stress, p' = -(sxx + syy + szz) / 3 > 0");
  const double q = ModifiedCamClay::deviatoric_stress(t), q2 = q * q;
  const double M = soil.critical_state_ratio;
  if (soil.overconsolidation_ratio) {
    // p'_c0 = OCR times the p'_c of the ellipse through the uniform start.
    soil.preconsolidation_pressure =
        *soil.overconsolidation_ratio * ModifiedCamClay::ellipse_through(pressure, q, M);
    soil.reference_pressure = soil.preconsolidation_pressure;
  }
  const double pc = soil.preconsolidation_pressure;
  const double yield = q2 / (M * M) + pressure * (pressure - pc);
  if (yield > 1e-12 * pc * pc)
    stress_loc.fail(given + " (p' = " + fmt(pressure) + " Pa, q = " + fmt(q) +
                    " Pa) lies outside the yield surface of soil.preconsolidation_pressure " +
                    fmt(pc) + " Pa; allowed a stress with q^2 / M^2 + p' (p' - p'_c0) <= 0");
  // The initial tangent bulk modulus p'_0 / kappa* (derive(), check and the wave speeds).
  s.soil.lame_lambda = pressure / soil.kappa_star - 2.0 * soil.shear_modulus / 3.0;
}

// "initial_state": {"type": "geostatic", ...} (reference §5). Needs a state-based soil model
// and vertical gravity, and excludes "initial". settling.method "static" solves it with the
// implicit scheme's quasi-static step (the keys it cannot use with other blocks are checked in
// scene.cpp).
GeostaticSpec parse_initial_state(const json& j, const Loc& loc, const Scene& s, bool has_initial) {
  enum class Type { geostatic };
  static const EnumTable<Type> kTypes = {{"geostatic", Type::geostatic}};
  peek_enum(j, loc, "type", kTypes);
  Obj o(j, loc, {"type", "water_table", "K0", "settling"}, "for type \"geostatic\"");
  const json& type = o.get("type");
  if (!is_state_based(s.soil.model))
    o.at("type").fail(type,
                      "needs a state-based soil model (the stress is kept when the displacements "
                      "are reset); soil.model \"neo_hookean_compaction\" and \"hencky_cauchy\" "
                      "are total models; allowed soil.model \"hencky\", \"drucker_prager\" or "
                      "\"modified_cam_clay\"");
  if (!s.has_water)
    o.at("type").fail(type,
                      "needs a \"water\" block (the stage sets hydrostatic pore pressures); "
                      "allowed in saturated scenes only");
  if (!(s.gravity[0] == 0.0 && s.gravity[1] < 0.0))
    o.at("type").fail(type, "needs vertical gravity; gravity is [" + fmt(s.gravity[0]) + ", " +
                                fmt(s.gravity[1]) + "]; allowed gravity [0, gy] with gy < 0");
  if (has_initial)
    o.at("type").fail(type,
                      "conflicts with the key \"initial\" (the geostatic stage sets the pore "
                      "pressure and the effective stress); allowed only one of initial, "
                      "initial_state");
  GeostaticSpec g;
  g.water_table = o.number("water_table");
  g.K0 = o.optional_number("K0");
  if (g.K0) check_positive(*g.K0, o.at("K0"));
  const Loc sloc = o.at("settling");
  const json& sj = o.get("settling");
  if (!sj.is_object()) not_an_object(sj, sloc);
  using M = GeostaticSpec::Settling;
  static const EnumTable<M> kMethods = {{"damped", M::damped}, {"static", M::static_}};
  const auto method_value = sj.find("method");
  if (method_value != sj.end() && !method_value->is_null())
    g.method = to_enum(*method_value, sloc / "method", kMethods);
  if (g.method == M::static_ && s.soil.model == SoilSpec::Model::modified_cam_clay)
    (sloc / "method")
        .fail(
            "\"static\" with soil.model \"modified_cam_clay\" is not yet supported (the "
            "static gravity solve has not been checked with its tangent); allowed \"damped\"");
  if (g.method == M::static_) {
    Obj settling(sj, sloc, {"method", "load_steps"}, "for method \"static\"");
    settling.get("method");
    const long steps = settling.optional_integer("load_steps", 1).value_or(g.load_steps);
    if (steps > 10000)
      settling.at("load_steps")
          .fail(std::to_string(steps) + " is out of range; allowed 1 <= load_steps <= 10000");
    g.load_steps = static_cast<int>(steps);
    settling.finish();
  } else {
    Obj settling(sj, sloc, {"method", "mass_damping", "velocity_tolerance", "min_time", "max_time"},
                 "for method \"damped\"");
    settling.find("method");
    g.settling_damping = settling.positive("mass_damping");
    g.velocity_tolerance = settling.positive_or("velocity_tolerance", g.velocity_tolerance);
    g.min_time = settling.optional_number("min_time");
    if (g.min_time) check_positive(*g.min_time, settling.at("min_time"));
    g.max_time = settling.positive("max_time");
    if (g.min_time && *g.min_time > g.max_time)
      settling.at("min_time")
          .fail(fmt(*g.min_time) +
                " is out of range; allowed min_time <= max_time = " + fmt(g.max_time));
    settling.finish();
  }
  o.finish();
  return g;
}

}  // namespace otm::scene_reader
