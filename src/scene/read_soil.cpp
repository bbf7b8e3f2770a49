// The soil block: the model, exactly two elastic constants, densities, porosity and, for
// Drucker-Prager, the strength parameters; for Modified Cam-Clay its own constants instead of
// the elastic pair.
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "scene/block_readers.hpp"

namespace otm::scene_reader {

namespace {

// Exactly two elastic constants -> (lame_lambda, shear_modulus); the implied Poisson ratio must
// lie in (-1, 0.5). Plane strain uses the 3D constants unchanged.
void parse_elastic_constants(Obj& o, SoilSpec& s) {
  static const std::vector<std::string> kKeys = {"young_modulus", "poisson_ratio", "bulk_modulus",
                                                 "shear_modulus", "lame_lambda"};
  json given = json::object();
  std::optional<double> E, nu, K, G, lambda;
  std::optional<double>* const slots[] = {&E, &nu, &K, &G, &lambda};
  for (std::size_t i = 0; i < kKeys.size(); ++i) {
    const std::string& key = kKeys[i];
    const auto v = o.optional_number(key);
    if (!v) continue;
    given[key] = *v;
    if (key == "poisson_ratio")
      check_open(*v, o.at(key), -1.0, 0.5);
    else if (key != "lame_lambda")
      check_positive(*v, o.at(key));
    *slots[i] = *v;
  }
  const Loc& loc = o.loc();
  if (given.size() != 2)
    loc.fail(given, "gives " + std::to_string(given.size()) +
                        (given.size() == 1 ? " elastic constant" : " elastic constants") +
                        "; allowed exactly two of " + plain_list(kKeys));

  double lam = 0.0, mu = 0.0;
  if (E && nu) {
    mu = *E / (2.0 * (1.0 + *nu));
    lam = *E * *nu / ((1.0 + *nu) * (1.0 - 2.0 * *nu));
  } else if (E && K) {
    mu = 3.0 * *K * *E / (9.0 * *K - *E);
    lam = 3.0 * *K * (3.0 * *K - *E) / (9.0 * *K - *E);
  } else if (E && G) {
    mu = *G;
    lam = *G * (*E - 2.0 * *G) / (3.0 * *G - *E);
  } else if (E && lambda) {
    const double r = std::sqrt(*E * *E + 9.0 * *lambda * *lambda + 2.0 * *E * *lambda);
    mu = (*E - 3.0 * *lambda + r) / 4.0;
    lam = *lambda;
  } else if (nu && K) {
    mu = 3.0 * *K * (1.0 - 2.0 * *nu) / (2.0 * (1.0 + *nu));
    lam = 3.0 * *K * *nu / (1.0 + *nu);
  } else if (nu && G) {
    mu = *G;
    lam = 2.0 * *G * *nu / (1.0 - 2.0 * *nu);
  } else if (nu && lambda) {
    if (*nu == 0.0)
      loc.fail(given, *lambda == 0.0
                          ? "do not determine shear_modulus; allowed another pair"
                          : "are inconsistent (poisson_ratio 0 needs lame_lambda 0); allowed "
                            "another pair");
    mu = *lambda * (1.0 - 2.0 * *nu) / (2.0 * *nu);
    lam = *lambda;
  } else if (K && G) {
    mu = *G;
    lam = *K - 2.0 * *G / 3.0;
  } else if (K && lambda) {
    mu = 1.5 * (*K - *lambda);
    lam = *lambda;
  } else {  // G && lambda
    mu = *G;
    lam = *lambda;
  }
  // Constants so small that lambda and G both underflow to 0 (5e-324) determine no material.
  if (lam == 0.0 && mu == 0.0) {
    std::size_t smallest = kKeys.size();
    for (std::size_t i = 0; i < kKeys.size(); ++i)
      if (kKeys[i] != "poisson_ratio" && *slots[i] &&
          (smallest == kKeys.size() || std::fabs(**slots[i]) < std::fabs(**slots[smallest])))
        smallest = i;
    o.at(kKeys[smallest])
        .fail(fmt(**slots[smallest]) +
              " is too small: lame_lambda and shear_modulus both come out as 0 (below the "
              "smallest double); allowed a " +
              kKeys[smallest] + " for which shear_modulus > 0");
  }
  // E, nu, K and G are checked where given; for the derived constants check the implied ones.
  const double implied_nu = lam / (2.0 * (lam + mu));
  if (!(implied_nu > -1.0 && implied_nu < 0.5))
    loc.fail(given,
             "imply poisson_ratio = " + fmt(implied_nu) + "; allowed -1 < poisson_ratio < 0.5");
  if (!(mu > 0.0) || !std::isfinite(mu) || !std::isfinite(lam))
    loc.fail(given, "imply shear_modulus = " + fmt(mu) + "; allowed shear_modulus > 0");
  s.lame_lambda = lam;
  s.shear_modulus = mu;
}

// Modified Cam-Clay (reference §7.3): lambda*, kappa*, M, the constant G, and the initial
// p'_c: uniform (preconsolidation_pressure, p'_c0) or from each point's initial stress
// (overconsolidation_ratio, OCR); exactly one of the two. Its bulk modulus p' / kappa* follows
// the stress; lame_lambda and, with an OCR, p'_c0 and p'_ref are set from the initial stress
// (check_cam_clay_start).
void parse_cam_clay_constants(Obj& o, SoilSpec& s) {
  s.lambda_star = o.number("lambda_star");
  check_open(s.lambda_star, o.at("lambda_star"), 0.0, 1.0);
  s.kappa_star = o.number("kappa_star");
  if (!(s.kappa_star > 0.0 && s.kappa_star < s.lambda_star))
    o.at("kappa_star")
        .fail(fmt(s.kappa_star) +
              " is out of range; allowed 0 < kappa_star < lambda_star = " + fmt(s.lambda_star));
  // M < 3: M = 6 sin(phi) / (3 - sin(phi)) in triaxial compression reaches 3 only at 90 deg.
  s.critical_state_ratio = o.number("critical_state_ratio");
  check_open(s.critical_state_ratio, o.at("critical_state_ratio"), 0.0, 3.0);
  s.shear_modulus = o.positive("shear_modulus");
  const bool uniform = o.find("preconsolidation_pressure") != nullptr;
  const bool ratio = o.find("overconsolidation_ratio") != nullptr;
  if (uniform && ratio)
    o.at("overconsolidation_ratio")
        .fail(
            "conflicts with the key soil.preconsolidation_pressure; allowed exactly one of "
            "preconsolidation_pressure (p'_c0 > 0, Pa) and overconsolidation_ratio (>= 1)");
  if (!uniform && !ratio)
    o.at("preconsolidation_pressure")
        .fail(
            "missing required key for model \"modified_cam_clay\"; allowed "
            "preconsolidation_pressure (p'_c0 > 0, Pa) or overconsolidation_ratio (>= 1)");
  if (uniform) {
    s.preconsolidation_pressure = o.positive("preconsolidation_pressure");
    s.reference_pressure = s.preconsolidation_pressure;
  } else {
    const double ocr = o.number("overconsolidation_ratio");
    if (!(ocr >= 1.0 && std::isfinite(ocr)))
      o.at("overconsolidation_ratio")
          .fail(fmt(ocr) +
                " is out of range; allowed 1 <= overconsolidation_ratio (p'_c over the p'_c "
                "of the ellipse through the initial stress; 1: normally consolidated)");
    s.overconsolidation_ratio = ocr;
  }
}

// An angle given in degrees, returned in radians.
double degrees(double value) {
  return value * std::acos(-1.0) / 180.0;
}

}  // namespace

SoilSpec parse_soil(const json& j, const Loc& loc) {
  using M = SoilSpec::Model;
  static const EnumTable<M> kModels = {{"hencky", M::hencky},
                                       {"neo_hookean_compaction", M::neo_hookean_compaction},
                                       {"hencky_cauchy", M::hencky_cauchy},
                                       {"drucker_prager", M::drucker_prager},
                                       {"modified_cam_clay", M::modified_cam_clay}};
  const M model = peek_enum(j, loc, "model", kModels);
  std::vector<std::string> keys = {"model"};
  if (model == M::modified_cam_clay) {
    for (const char* key : {"lambda_star", "kappa_star", "critical_state_ratio", "shear_modulus",
                            "preconsolidation_pressure", "overconsolidation_ratio"})
      keys.emplace_back(key);
  } else {
    for (const char* key :
         {"young_modulus", "poisson_ratio", "bulk_modulus", "shear_modulus", "lame_lambda"})
      keys.emplace_back(key);
  }
  for (const char* key : {"solid_density", "porosity", "grain_bulk_modulus"})
    keys.emplace_back(key);
  if (model == M::drucker_prager) {
    for (const char* key : {"friction_angle", "dilatancy_angle", "cohesion", "hardening",
                            "residual_cohesion", "cone"})
      keys.emplace_back(key);
  }
  const char* context = model == M::drucker_prager      ? "for model \"drucker_prager\""
                        : model == M::modified_cam_clay ? "for model \"modified_cam_clay\""
                                                        : "";
  Obj o(j, loc, keys, context);
  SoilSpec s;
  s.model = o.enumeration("model", kModels);
  if (model == M::modified_cam_clay)
    parse_cam_clay_constants(o, s);
  else
    parse_elastic_constants(o, s);
  s.solid_density = o.positive("solid_density");
  s.porosity = o.number("porosity");
  check_open(s.porosity, o.at("porosity"), 0.0, 1.0);
  s.grain_bulk_modulus = o.positive_or("grain_bulk_modulus", s.grain_bulk_modulus);
  if (model == M::drucker_prager) {
    // Reference §4.1; angles in degrees in the scene.
    const double phi = o.number("friction_angle");
    if (!(phi >= 0.0 && phi < 90.0))
      o.at("friction_angle")
          .fail(fmt(phi) + " is out of range; allowed 0 <= friction_angle < 90 (degrees)");
    const double psi = o.number("dilatancy_angle");
    if (!(psi > -90.0 && psi <= phi))
      o.at("dilatancy_angle")
          .fail(fmt(psi) + " is out of range; allowed -90 < dilatancy_angle <= friction_angle = " +
                fmt(phi) + " (degrees)");
    s.friction_angle = degrees(phi);
    s.dilatancy_angle = degrees(psi);
    s.cohesion = o.number("cohesion");
    if (!(s.cohesion >= 0.0))
      o.at("cohesion").fail(fmt(s.cohesion) + " is out of range; allowed cohesion >= 0 (Pa)");
    s.hardening = o.number_or("hardening", 0.0);
    s.residual_cohesion = o.number_or("residual_cohesion", 0.0);
    if (!(s.residual_cohesion >= 0.0 && s.residual_cohesion <= s.cohesion))
      o.at("residual_cohesion")
          .fail(fmt(s.residual_cohesion) +
                " is out of range; allowed 0 <= residual_cohesion <= cohesion = " +
                fmt(s.cohesion) + " (Pa)");
    static const EnumTable<ConeMatching> kCones = {{"outer", ConeMatching::outer},
                                                   {"inner", ConeMatching::inner},
                                                   {"plane_strain", ConeMatching::plane_strain}};
    s.cone = o.enumeration_or("cone", kCones, ConeMatching::plane_strain);
  }
  o.finish();
  return s;
}

}  // namespace otm::scene_reader
