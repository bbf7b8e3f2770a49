// The geostatic stage's set-up (app/geostatic.cpp, reference §5): K0 given, 1 - sin(phi) for
// Drucker-Prager, nu / (1 - nu) for the elastic models; the hydrostatic pore pressure below the
// water table; the body's top surface; and the K0 state of every point from the overburden
// above it, buoyant below the table, as the elastic state b^e of that stress.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "app/geostatic.hpp"
#include "app/run.hpp"
#include "support/scene_errors.hpp"

namespace otm {

namespace {

// Point i of the 10 m square (top at y = 10, water table at 6 m, mixture density rho): its b^e
// holds the K0 stress of its overburden; returns sigma'_v.
double expect_k0_stress(const Model& m, std::size_t i, double K0, double rho) {
  const Points& p = m.state.points;
  const double g = 9.81, y = p.y[i];
  const double vertical = rho * g * (10.0 - y) - 1000.0 * g * std::max(0.0, 6.0 - y);
  const SymTensor b{p.be_xx[i], p.be_yy[i], p.be_zz[i], p.be_xy[i]};
  const SymTensor tau = trial_kirchhoff_stress(m.settings.material, Tensor2{}, Tensor2{}, b);
  EXPECT_NEAR(tau.yy, -vertical, 1e-8 * vertical) << "point " << i;
  EXPECT_NEAR(tau.xx, -K0 * vertical, 1e-8 * vertical) << "point " << i;
  EXPECT_NEAR(tau.zz, -K0 * vertical, 1e-8 * vertical) << "point " << i;
  EXPECT_NEAR(tau.xy, 0.0, 1e-8 * vertical) << "point " << i;
  return vertical;
}

}  // namespace

TEST(GeostaticSetUp, K0OfTheSoil) {
  nlohmann::json j = test::drucker_prager_scene();  // phi = 15 degrees
  EXPECT_NEAR(geostatic_K0(test::parse(j)), 1.0 - std::sin(15.0 * M_PI / 180.0), 1e-15);
  j["initial_state"]["K0"] = 0.55;
  EXPECT_EQ(geostatic_K0(test::parse(j)), 0.55);
  j["soil"] = {{"model", "hencky"},
               {"young_modulus", 5e7},
               {"poisson_ratio", 0.3},
               {"solid_density", 2647},
               {"porosity", 0.322}};
  j["initial_state"].erase("K0");
  EXPECT_NEAR(geostatic_K0(test::parse(j)), 0.3 / 0.7, 1e-12);
}

TEST(GeostaticSetUp, HydrostaticPressureBelowTheWaterTable) {
  Model m = prepare_model(test::parse(test::drucker_prager_scene()));
  set_hydrostatic_pore_pressure(m, 6.0);
  const Points& p = m.state.points;
  for (std::size_t i = 0; i < p.count; ++i) {
    const double expected = p.y[i] < 6.0 ? 1000.0 * 9.81 * (6.0 - p.y[i]) : 0.0;
    EXPECT_NEAR(p.pore_pressure[i], expected, 1e-9) << "point " << i;
    EXPECT_EQ(p.pore_pressure0[i], p.pore_pressure[i]);
  }
}

TEST(GeostaticSetUp, TopSurfaceOfAnEmbankment) {
  const Scene s =
      parse_scene(test::embankment_soil_on(test::embankment_geometry(1.0)).dump(), "e.json");
  const Discretisation mesh = discretise(s.geometry, s.file);
  const TopSurface top = top_surface(mesh);
  EXPECT_NEAR(top.top_at(0.0), 20.0, 1e-9);    // the crest
  EXPECT_NEAR(top.top_at(15.0), 15.0, 1e-9);   // the slope: 20 - (15 - 5) / 2
  EXPECT_NEAR(top.top_at(-40.0), 10.0, 1e-9);  // the foundation beyond the toe
}

TEST(GeostaticSetUp, K0StateFromTheOverburden) {
  nlohmann::json j = test::drucker_prager_scene();  // 10 m square, top at y = 10
  j["initial_state"]["water_table"] = 6.0;
  const Scene scene = test::parse(j);
  Discretisation mesh;
  Model m = prepare_model(scene, &mesh);
  apply_k0_state(m, scene, top_surface(mesh));
  const double K0 = geostatic_K0(scene), g = 9.81;
  const double rho = 0.322 * 1000 + 0.678 * 2647;
  const Points& p = m.state.points;
  for (std::size_t i = 0; i < p.count; ++i) {
    const double y = p.y[i];
    expect_k0_stress(m, i, K0, rho);
    EXPECT_NEAR(p.pore_pressure[i], 1000.0 * g * std::max(0.0, 6.0 - y), 1e-9);
  }
}

}  // namespace otm

namespace otm {

namespace {

// The 10 m square of test::drucker_prager_scene() with a Modified Cam-Clay soil of the given
// OCR and the water table at y = 6 m.
nlohmann::json clay_square(double ocr) {
  nlohmann::json j = test::drucker_prager_scene();
  j["soil"] = {{"model", "modified_cam_clay"}, {"lambda_star", 0.035},
               {"kappa_star", 0.0035},         {"critical_state_ratio", 1.2},
               {"shear_modulus", 18e6},        {"overconsolidation_ratio", ocr},
               {"solid_density", 2647},        {"porosity", 0.322}};
  j["initial_state"]["water_table"] = 6.0;
  return j;
}

}  // namespace

TEST(GeostaticSetUp, K0OfCamClayIsOneMinusSinPhiCs) {
  nlohmann::json j = clay_square(1.3);
  // sin(phi_cs) = 3 M / (6 + M) = 0.5 for M = 1.2.
  EXPECT_NEAR(geostatic_K0(test::parse(j)), 0.5, 1e-15);
  j["soil"]["critical_state_ratio"] = 0.9;
  EXPECT_NEAR(geostatic_K0(test::parse(j)), 1.0 - 2.7 / 6.9, 1e-15);
  j["initial_state"]["K0"] = 0.7;
  EXPECT_EQ(geostatic_K0(test::parse(j)), 0.7);
}

// Each point: the K0 stress of its overburden as b^e, and p'_c = OCR (p' + q^2 / (M^2 p')) of
// that stress; p'_ref is the p'_c at the base (y = 0): sigma'_v = rho g 10 m - rho_w g 6 m.
TEST(GeostaticSetUp, CamClayK0StateWithThePreconsolidationOfItsOcr) {
  const double ocr = 1.3, K0 = 0.5, M = 1.2, g = 9.81;
  const Scene scene = test::parse(clay_square(ocr));
  const double rho = 0.322 * 1000 + 0.678 * 2647;
  const auto ellipse = [&](double vertical) {
    const double pressure = (1.0 + 2.0 * K0) * vertical / 3.0, q = (1.0 - K0) * vertical;
    return pressure + q * q / (M * M * pressure);
  };
  const double base = rho * g * 10.0 - 1000.0 * g * 6.0;
  EXPECT_NEAR(scene.soil.reference_pressure, ocr * ellipse(base), 1e-9 * base);
  EXPECT_EQ(scene.soil.preconsolidation_pressure, 0.0);
  Discretisation mesh;
  Model m = prepare_model(scene, &mesh);
  apply_k0_state(m, scene, top_surface(mesh));
  const Points& p = m.state.points;
  for (std::size_t i = 0; i < p.count; ++i) {
    const double vertical = expect_k0_stress(m, i, K0, rho);
    EXPECT_NEAR(p.preconsolidation[i], ocr * ellipse(vertical), 1e-12 * ellipse(vertical));
  }
}

// At the surface sigma'_v = 0: the point starts at the floor p' = 1e-3 p'_ref (an isotropic
// compression added), finite, with p'_c = OCR p'_floor; the points below are not touched.
TEST(GeostaticSetUp, CamClayPointAtTheSurfaceStartsAtTheFloorOfP) {
  const double ocr = 1.5;
  const Scene scene = test::parse(clay_square(ocr));
  Discretisation mesh;
  Model m = prepare_model(scene, &mesh);
  Points& p = m.state.points;
  std::size_t highest = 0;
  for (std::size_t i = 0; i < p.count; ++i)
    if (p.y[i] > p.y[highest]) highest = i;
  p.y[highest] = 10.0;  // on the top surface
  apply_k0_state(m, scene, top_surface(mesh));
  const double floor = kCamClayPressureFloor * scene.soil.reference_pressure;
  EXPECT_GT(floor, 0.0);
  const std::size_t i = highest;
  const SymTensor b{p.be_xx[i], p.be_yy[i], p.be_zz[i], p.be_xy[i]};
  for (const double v : {b.xx, b.yy, b.zz, b.xy}) EXPECT_TRUE(std::isfinite(v));
  const SymTensor tau = trial_kirchhoff_stress(m.settings.material, Tensor2{}, Tensor2{}, b);
  for (const double t : {tau.xx, tau.yy, tau.zz}) EXPECT_NEAR(t, -floor, 1e-9 * floor);
  EXPECT_NEAR(tau.xy, 0.0, 1e-9 * floor);
  EXPECT_NEAR(p.preconsolidation[i], ocr * floor, 1e-12 * floor);
  // The floor is the p' of about 1.5 cm of soil: every other point keeps its K0 stress.
  for (std::size_t k = 0; k < p.count; ++k) {
    if (k == i) continue;
    const SymTensor bk{p.be_xx[k], p.be_yy[k], p.be_zz[k], p.be_xy[k]};
    const SymTensor t = trial_kirchhoff_stress(m.settings.material, Tensor2{}, Tensor2{}, bk);
    EXPECT_NEAR(t.xx / t.yy, 0.5, 1e-9) << "point " << k;
  }
}

}  // namespace otm
