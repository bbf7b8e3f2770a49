// Geostatic initial stage (reference §5, "Decision: the initial state", and its assertion 1):
// hydrostatic pore pressure, K0 stresses from the overburden, drained settling with mass
// damping, reset to the settled configuration. Coarse versions: a saturated level layer with
// the water table at its top, and a trapezoidal embankment on a layer (a Gmsh polygon) with
// the water table at the layer top. Soil and water of the seed's embankment slide
// (Drucker-Prager, phi = 15, psi = 5, c = 50 kPa; the K0 state is inside the cone). With an
// elastic Hencky soil, the static gravity solve (settling.method = "static") against the
// damped settling on the level layer, and its exit 3 when a load step cannot converge.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <functional>

#include "core/lme_metric.hpp"
#include "physics/mixture.hpp"
#include "support/physics_util.hpp"

using nlohmann::json;
using namespace otm;

namespace {

constexpr double kG = 9.81, kRhoW = 1000.0;

json embankment_soil() {
  return {{"model", "drucker_prager"}, {"young_modulus", 50e6}, {"poisson_ratio", 0.3},
          {"solid_density", 2647},     {"porosity", 0.322},     {"friction_angle", 15},
          {"dilatancy_angle", 5},      {"cohesion", 5e4},       {"hardening", -2e4},
          {"cone", "plane_strain"}};
}

json geostatic_scene(const json& geometry, const json& boundaries, double water_table) {
  return {{"geometry", geometry},
          {"soil", embankment_soil()},
          {"water", {{"bulk_modulus", 1e7}, {"density", kRhoW}, {"permeability", 1e-5}}},
          {"gravity", {0, -kG}},
          {"initial_state",
           {{"type", "geostatic"},
            {"water_table", water_table},
            {"settling", {{"mass_damping", 40}, {"velocity_tolerance", 1e-3}, {"max_time", 3}}}}},
          {"boundaries", boundaries},
          {"time", {{"end", 1e-9}, {"cfl", 0.8}}},
          {"output", {{"vtu", false}}}};
}

json level_layer() {
  return geostatic_scene({{"type", "rectangle"}, {"width", 10}, {"height", 10}, {"spacing", 0.5}},
                         {{"left", {{"u_x", "fixed"}, {"w_x", "fixed"}}},
                          {"right", {{"u_x", "fixed"}, {"w_x", "fixed"}}},
                          {"bottom", {{"u_x", "fixed"}, {"u_y", "fixed"}, {"w_y", "fixed"}}}},
                         10.0);
}

// Layer 70 m x 5 m, embankment 4 m high with 6 m wide slopes and a 30 m crest on x = 35.
json embankment() {
  return geostatic_scene(
      {{"type", "polygon"},
       {"vertices", {{0, 0}, {70, 0}, {70, 5}, {56, 5}, {50, 9}, {20, 9}, {14, 5}, {0, 5}}},
       {"edge_names",
        {"base", "right", "right_berm", "right_slope", "crest", "left_slope", "left_berm", "left"}},
       {"spacing", 1.0}},
      {{"left", {{"u_x", "fixed"}, {"w_x", "fixed"}}},
       {"right", {{"u_x", "fixed"}, {"w_x", "fixed"}}},
       {"base", {{"u_x", "fixed"}, {"u_y", "fixed"}, {"w_y", "fixed"}}}},
      5.0);
}

struct Checked {
  double worst_pressure = 0.0;  // max |p - rho_w g depth| [Pa]
  double worst_vertical = 0.0;  // max |sigma'_v / overburden - 1| of the bands on the axis
  double worst_point = 0.0;     // the same for single points (for the record)
  int bands = 0;
};

// After the stage (first observer call: the initial state of the dynamic run). sigma'_v on the
// axis is read as the volume average over horizontal bands of height h and the given width:
// single points carry a checkerboard of about gamma' h / 3 (one point per triangle, two
// triangles per node cell; irregular on a Gmsh mesh) that does not belong to the overburden.
Checked check_state(const Model& m, double water_table, double top, double axis_x, double spacing,
                    double half_width, double bottom_excluded = 0.0) {
  Checked c;
  const Points& p = m.state.points;
  const double rho = p.density[0];
  const int band_count = static_cast<int>(std::ceil(top / spacing)) + 1;
  std::vector<double> stress(band_count, 0.0), reference(band_count, 0.0);
  for (std::size_t i = 0; i < p.count; ++i) {
    const double depth = std::max(0.0, water_table - p.y[i]);
    c.worst_pressure =
        std::max(c.worst_pressure, std::abs(p.pore_pressure[i] - kRhoW * kG * depth));
    if (std::abs(p.x[i] - axis_x) > half_width) continue;
    const double overburden =
        rho * kG * (top - p.y[i]) - kRhoW * kG * std::max(0.0, std::min(top, water_table) - p.y[i]);
    const int band = static_cast<int>(std::floor(p.y[i] / spacing + 0.5));  // around node rows
    stress[band] += p.volume[i] * -p.syy[i];
    reference[band] += p.volume[i] * overburden;
    if (top - p.y[i] > spacing)
      c.worst_point = std::max(c.worst_point, std::abs(-p.syy[i] / overburden - 1.0));
  }
  for (int b = 0; b < band_count; ++b) {
    if (reference[b] == 0.0 || top - b * spacing < 1.5 * spacing) continue;  // empty or surface
    if ((b + 0.5) * spacing <= bottom_excluded) continue;
    c.worst_vertical = std::max(c.worst_vertical, std::abs(stress[b] / reference[b] - 1.0));
    ++c.bands;
  }
  return c;
}

double max_speed(const Model& m) {
  double v = 0.0;
  for (std::size_t a = 0; a < m.state.nodes.count; ++a)
    v = std::max(v, std::hypot(m.state.nodes.vx[a], m.state.nodes.vy[a]));
  return v;
}

}  // namespace

TEST(Geostatic, LevelLayerIsHydrostaticWithK0StressesAndAtRest) {
  const Scene scene = test::scene_from(level_layer(), "level_layer");
  const std::string dir = test::temp_dir("level");
  Checked c;
  bool first = true;
  const RunResult r = test::run_quiet(scene, dir, [&](const Model& m) {
    if (!first) return;
    first = false;
    c = check_state(m, 10.0, 10.0, 5.0, 0.5, 0.5);
    EXPECT_EQ(m.state.time, 0.0);
    EXPECT_EQ(max_speed(m), 0.0);  // velocities reset
    for (std::size_t i = 0; i < m.state.points.count; ++i) {
      ASSERT_EQ(m.state.points.J[i], 1.0);
      ASSERT_EQ(m.state.points.x0[i], m.state.points.x[i]);
      ASSERT_EQ(m.state.points.pore_pressure0[i], m.state.points.pore_pressure[i]);
    }
  });
  ASSERT_EQ(r.status, "completed") << r.message;
  const json s = test::read_json(dir + "/summary.json")["initial_state"];
  std::printf(
      "level layer: settled in %d steps, %.3f s, max |v| %.2e m/s; worst |p - p_hyd| "
      "%.3g Pa, worst sigma'_v error on the axis %.4f (%d bands; single points %.4f)\n",
      s["settling_steps"].get<int>(), s["settling_time"].get<double>(),
      s["max_velocity"].get<double>(), c.worst_pressure, c.worst_vertical, c.bands, c.worst_point);
  EXPECT_TRUE(s["converged"].get<bool>());
  EXPECT_LT(s["max_velocity"].get<double>(), 1e-3);
  EXPECT_NEAR(s["K0"].get<double>(), 1.0 - std::sin(15.0 * M_PI / 180.0), 1e-12);
  EXPECT_LE(c.worst_pressure, 0.01 * kRhoW * kG * 10.0);
  EXPECT_GE(c.bands, 18);
  EXPECT_LE(c.worst_vertical, 0.03);
}

TEST(Geostatic, EmbankmentOnALayerSettlesWithOverburdenUnderTheCrest) {
  const Scene scene = test::scene_from(embankment(), "embankment");
  const std::string dir = test::temp_dir("embankment");
  Checked c;
  bool first = true;
  const RunResult r = test::run_quiet(scene, dir, [&](const Model& m) {
    // The two bands on the fixed base of the Gmsh mesh are left out: there the checkerboard
    // does not average out in a band (measured: +2.2% and -4.5%, -2.5% together).
    if (first) c = check_state(m, 5.0, 9.0, 35.0, 1.0, 3.0, 1.5);
    first = false;
  });
  ASSERT_EQ(r.status, "completed") << r.message;
  const json s = test::read_json(dir + "/summary.json")["initial_state"];
  std::printf(
      "embankment: settled in %d steps, %.3f s, max |v| %.2e m/s; worst |p - p_hyd| %.3g "
      "Pa, worst sigma'_v error under the crest %.4f (%d bands; single points %.4f)\n",
      s["settling_steps"].get<int>(), s["settling_time"].get<double>(),
      s["max_velocity"].get<double>(), c.worst_pressure, c.worst_vertical, c.bands, c.worst_point);
  EXPECT_TRUE(s["converged"].get<bool>());
  EXPECT_LT(s["max_velocity"].get<double>(), 1e-3);
  EXPECT_LE(c.worst_pressure, 0.01 * kRhoW * kG * 5.0);
  EXPECT_GE(c.bands, 6);
  EXPECT_LE(c.worst_vertical, 0.03);
}

TEST(Geostatic, LevelLayerStaysStillInTheDynamicContinuation) {
  json j = level_layer();
  j["time"]["end"] = 0.5;
  j["initial_state"]["settling"]["velocity_tolerance"] = 1e-4;
  const Scene scene = test::scene_from(j, "level_still");
  const std::string dir = test::temp_dir("still");
  double largest = 0.0, largest_excess = 0.0;
  const RunResult r = test::run_quiet(scene, dir, [&](const Model& m) {
    largest = std::max(largest, max_speed(m));
    for (std::size_t i = 0; i < m.state.points.count; ++i)
      largest_excess = std::max(largest_excess, std::abs(m.state.points.pore_pressure[i] -
                                                         m.state.points.pore_pressure0[i]));
  });
  ASSERT_EQ(r.status, "completed") << r.message;
  std::printf("dynamic continuation over 0.5 s: max |v| %.3e m/s, max |p - p0| %.3g Pa\n", largest,
              largest_excess);
  EXPECT_LT(largest, 1e-3);
  EXPECT_LT(largest_excess, 1e-3 * kRhoW * kG * 10.0);
}

// The damped settling is explicit in an implicit run too: time.dt is then Newton's step (here
// 0.05 s, about 20 explicit critical steps), and the stage must keep to its own critical step.
// Measured before the fix: the main job implicit at dt = 0.005 s stopped in its settling at
// step 8 with a point thrown out of the mesh.
TEST(Geostatic, DampedSettlingOfAnImplicitRunKeepsToTheExplicitCriticalStep) {
  json j = level_layer();
  j["time"]["end"] = 0.1;
  auto settle_with = [&](const json& scene_json, const std::string& name) {
    const std::string dir = test::temp_dir(name);
    const RunResult r = test::run_quiet(test::scene_from(scene_json, name), dir);
    EXPECT_EQ(r.status, "completed") << name << ": " << r.message;
    return test::read_json(dir + "/summary.json")["initial_state"];
  };
  const json explicit_stage = settle_with(j, "settle_explicit");
  j["solver"] = {{"scheme", "implicit"}};
  j["time"]["dt"] = 0.05;
  const json implicit_stage = settle_with(j, "settle_implicit");
  EXPECT_TRUE(implicit_stage["converged"].get<bool>());
  EXPECT_LT(implicit_stage["dt"].get<double>(), 0.05 / 10);
  EXPECT_EQ(implicit_stage["dt"].get<double>(), explicit_stage["dt"].get<double>());
  EXPECT_EQ(implicit_stage["settling_steps"], explicit_stage["settling_steps"]);
}

// The energy balance of a geostatic-then-dynamic run (summary.json energy): the level layer
// loaded on top after the stage consolidates and compacts under the hydrostatic p0, whose
// internal force p0 V grad N (in both momentum equations) then does work that is neither
// stored ((p - p0)^2 V / 2Q) nor external: initial_pore_pressure_work. With it the balance
// closes to far below 1% of the run's energy level max(|W|, E_k + E_s, E_0); without it the
// residual is a large part of that level.
TEST(Geostatic, EnergyBalanceOfALoadedLayerCountsTheWorkOfTheInitialPorePressure) {
  json j = level_layer();
  j["water"]["permeability"] = 1e-2;  // c_v ~ 7 m^2/s: it consolidates within the run
  j["loads"] = {{{"boundary", "top"},
                 {"traction", {0, -5e4}},
                 {"time_function", {{"type", "half_cosine"}, {"duration", 0.2}}}}};
  j["time"]["end"] = 1.0;
  const Scene scene = test::scene_from(j, "level_loaded");
  const std::string dir = test::temp_dir("loaded");
  const RunResult r = test::run_quiet(scene, dir);
  ASSERT_EQ(r.status, "completed") << r.message;
  const json e = test::read_json(dir + "/summary.json")["energy"];
  const double level = e["level"].get<double>(), residual = e["residual"].get<double>();
  const double p0_work = e["initial_pore_pressure_work"].get<double>();
  const double W = e["external_work"].get<double>() + p0_work;
  const double Ek_Es = e["kinetic"].get<double>() + e["stored"].get<double>();
  std::printf(
      "loaded layer: external work %.6g J/m, work of p0 %.6g J/m, residual %.3g J/m; level "
      "%.6g J/m: error %.3e (%.3e without the p0 work), against the budget %.3e\n",
      e["external_work"].get<double>(), p0_work, residual, level, std::abs(residual) / level,
      std::abs(residual + p0_work) / level, e["balance_error"].get<double>());
  EXPECT_DOUBLE_EQ(level, std::max({std::abs(W), Ek_Es, e["initial"].get<double>()}));
  EXPECT_DOUBLE_EQ(e["balance_error_level"].get<double>(), std::abs(residual) / level);
  EXPECT_LT(p0_work, 0.0);  // the layer compacts: p0 resists
  EXPECT_LT(std::abs(residual), 0.01 * level);
  EXPECT_GT(std::abs(residual + p0_work), 0.1 * level);
}

namespace {

// The settled state of the level layer (the first observer call, after the reset).
struct Settled {
  std::vector<double> node_x, node_y, point_x, point_y, volume, sxx, syy;
  double plastic_strain = 0.0;  // the largest equivalent plastic strain
  Checked checked;
  json summary;
};

json hencky_level_layer(const json& settling) {
  json j = level_layer();
  j["soil"] = {{"model", "hencky"},
               {"young_modulus", 50e6},
               {"poisson_ratio", 0.3},
               {"solid_density", 2647},
               {"porosity", 0.322}};
  j["initial_state"]["settling"] = settling;
  return j;
}

Settled settle(const json& layer, const std::string& name) {
  const Scene scene = test::scene_from(layer, name);
  const std::string dir = test::temp_dir(name);
  Settled s;
  bool first = true;
  const RunResult r = test::run_quiet(scene, dir, [&](const Model& m) {
    if (!first) return;
    first = false;
    s.node_x = m.state.nodes.x;
    s.node_y = m.state.nodes.y;
    s.point_x = m.state.points.x;
    s.point_y = m.state.points.y;
    s.volume = m.state.points.volume;
    s.sxx = m.state.points.sxx;
    s.syy = m.state.points.syy;
    for (const double e : m.state.points.plastic_strain)
      s.plastic_strain = std::max(s.plastic_strain, e);
    s.checked = check_state(m, 10.0, 10.0, 5.0, 0.5, 0.5);
  });
  EXPECT_EQ(r.status, "completed") << r.message;
  s.summary = test::read_json(dir + "/summary.json")["initial_state"];
  return s;
}

// sigma'_yy and sigma'_xx averaged over horizontal bands of height h = 0.5 m around the node
// rows on the axis (|x - 5| <= h), as check_state reads sigma'_v.
std::vector<std::array<double, 2>> axis_bands(const Settled& s) {
  std::vector<std::array<double, 2>> sum(21, {0.0, 0.0});
  std::vector<double> volume(21, 0.0);
  for (std::size_t i = 0; i < s.syy.size(); ++i) {
    if (std::abs(s.point_x[i] - 5.0) > 0.5) continue;
    const auto band = static_cast<std::size_t>(std::floor(s.point_y[i] / 0.5 + 0.5));
    sum[band][0] += s.volume[i] * s.syy[i];
    sum[band][1] += s.volume[i] * s.sxx[i];
    volume[band] += s.volume[i];
  }
  std::vector<std::array<double, 2>> bands;
  for (std::size_t b = 0; b < sum.size(); ++b)
    if (volume[b] > 0.0) bands.push_back({sum[b][0] / volume[b], sum[b][1] / volume[b]});
  return bands;
}

}  // namespace

// The static gravity solve (settling.method = "static", schemes/implicit/static_gravity.hpp)
// against the damped settling on the level layer, with an elastic Hencky soil of the same E, nu and
// densities, in 2 load steps. The damped stage stops at max |v| < v_tol (1e-5 m/s here, so that
// the comparison is sharp), which leaves it off the equilibrium by about v_tol / omega_1 in
// displacement (omega_1 = pi c / 2H, c = sqrt(M / rho): the layer's first drained mode) and
// rho c v_tol in stress (the stress of a wave of that particle speed): the tolerances are
// twice those, 7.1e-7 m and 7.5 Pa, against settled displacements of 1e-4 m (asserted above 50
// times the tolerance). Stresses are compared as axis-band averages (single points carry the
// checkerboard). The static state is in equilibrium to the Newton tolerance
// (|R| / |W| <= solver.newton_tolerance = 1e-8) and its sigma'_v on the axis bands is the
// overburden within the damped test's 3%. The wall times of both are printed.
// The level layer of `layer(settling)` settled both ways, compared as described above.
void expect_static_agrees_with_damped(const std::function<json(const json&)>& layer,
                                      const std::string& label) {
  constexpr double kVelocityTolerance = 1e-5, kE = 50e6, kNu = 0.3, kH = 10.0;
  const double M = kE * (1.0 - kNu) / ((1.0 + kNu) * (1.0 - 2.0 * kNu));
  const double rho = mixture_density(0.322, kRhoW, 2647.0);
  const double c = std::sqrt(M / rho), omega = M_PI * c / (2.0 * kH);
  const double du_tolerance = 2.0 * kVelocityTolerance / omega;
  const double stress_tolerance = 2.0 * rho * c * kVelocityTolerance;
  const Settled damped = settle(
      layer({{"mass_damping", 40}, {"velocity_tolerance", kVelocityTolerance}, {"max_time", 3}}),
      "level_damped");
  const Settled statik = settle(layer({{"method", "static"}, {"load_steps", 2}}), "level_static");
  ASSERT_EQ(damped.node_x.size(), statik.node_x.size());
  ASSERT_EQ(damped.syy.size(), statik.syy.size());
  const Scene scene = test::scene_from(layer({{"method", "static"}}), "mesh");
  const Discretisation mesh = discretise(scene.geometry, scene.file);
  double du_damped = 0.0, du_static = 0.0, du = 0.0;
  for (std::size_t a = 0; a < mesh.node_x.size(); ++a) {
    du_damped = std::max(du_damped, std::hypot(damped.node_x[a] - mesh.node_x[a],
                                               damped.node_y[a] - mesh.node_y[a]));
    du_static = std::max(du_static, std::hypot(statik.node_x[a] - mesh.node_x[a],
                                               statik.node_y[a] - mesh.node_y[a]));
    du = std::max(
        du, std::hypot(statik.node_x[a] - damped.node_x[a], statik.node_y[a] - damped.node_y[a]));
  }
  double ds_yy = 0.0, ds_xx = 0.0, sv_max = 0.0;
  for (std::size_t i = 0; i < damped.syy.size(); ++i) {
    ds_yy = std::max(ds_yy, std::abs(statik.syy[i] - damped.syy[i]));
    ds_xx = std::max(ds_xx, std::abs(statik.sxx[i] - damped.sxx[i]));
    sv_max = std::max(sv_max, -statik.syy[i]);
  }
  const auto bands_damped = axis_bands(damped), bands_static = axis_bands(statik);
  ASSERT_EQ(bands_damped.size(), bands_static.size());
  double dband_yy = 0.0, dband_xx = 0.0;
  for (std::size_t b = 0; b < bands_static.size(); ++b) {
    dband_yy = std::max(dband_yy, std::abs(bands_static[b][0] - bands_damped[b][0]));
    dband_xx = std::max(dband_xx, std::abs(bands_static[b][1] - bands_damped[b][1]));
  }
  const json& n = statik.summary["newton"];
  std::printf(
      "level layer, %s: damped %d steps %.3f s, max |v| %.2e m/s, wall %.2f s; static %d "
      "load steps, %d passes, %d Newton iterations, |R|/|W| %.2e, wall %.2f s\n"
      "  max |u| damped %.3e m, static %.3e m, max |u_static - u_damped| %.3e m; max "
      "|d sigma'_yy| %.3g Pa, |d sigma'_xx| %.3g Pa (max sigma'_v %.4g Pa); on the axis bands "
      "%.3g Pa, %.3g Pa\n"
      "  sigma'_v on the axis bands: damped %.4f, static %.4f (%d bands); tolerances %.3g m, %.3g "
      "Pa; largest plastic strain damped %.3g, static %.3g\n",
      label.c_str(), damped.summary["settling_steps"].get<int>(),
      damped.summary["settling_time"].get<double>(), damped.summary["max_velocity"].get<double>(),
      damped.summary["wall_seconds"].get<double>(), n["load_steps"].get<int>(),
      n["equilibrium_passes"].get<int>(), n["iterations"].get<int>(),
      n["equilibrium_residual"].get<double>(), statik.summary["wall_seconds"].get<double>(),
      du_damped, du_static, du, ds_yy, ds_xx, sv_max, dband_yy, dband_xx,
      damped.checked.worst_vertical, statik.checked.worst_vertical, statik.checked.bands,
      du_tolerance, stress_tolerance, damped.plastic_strain, statik.plastic_strain);
  EXPECT_TRUE(damped.summary["converged"].get<bool>());
  EXPECT_GT(du_static, 50.0 * du_tolerance);  // the solve moved the layer
  EXPECT_LE(du, du_tolerance);
  EXPECT_LE(dband_yy, stress_tolerance);
  EXPECT_LE(dband_xx, stress_tolerance);
  EXPECT_EQ(statik.summary["method"], "static");
  EXPECT_TRUE(statik.summary["converged"].get<bool>());
  EXPECT_LE(n["equilibrium_residual"].get<double>(), 1e-8);
  EXPECT_GE(statik.checked.bands, 18);
  EXPECT_LE(statik.checked.worst_vertical, 0.03);
  EXPECT_LE(statik.checked.worst_pressure, 0.01 * kRhoW * kG * 10.0);
}

TEST(Geostatic, StaticGravitySolveAgreesWithDampedSettlingOnAnElasticLevelLayer) {
  expect_static_agrees_with_damped(hencky_level_layer, "Hencky");
}

// The same with the embankment's Drucker-Prager soil (reference §5): its return map runs in the
// static solve's residual and tangent; the K0 state stays inside the cone (no plastic strain in
// either settling).
TEST(Geostatic, StaticGravitySolveAgreesWithDampedSettlingOnADruckerPragerLevelLayer) {
  expect_static_agrees_with_damped(
      [](const json& settling) {
        json j = level_layer();
        j["initial_state"]["settling"] = settling;
        return j;
      },
      "Drucker-Prager");
}

// Tied sides (each left node moves with the right node at its height, the embankment's
// free-field columns) instead of walls: one unknown per pair in the static solve as in the
// implicit scheme (schemes/implicit/dof_map.hpp).
TEST(Geostatic, StaticGravitySolveAgreesWithDampedSettlingWithTiedSides) {
  expect_static_agrees_with_damped(
      [](const json& settling) {
        json j = hencky_level_layer(settling);
        j["boundaries"]["left"] = {{"w_x", "fixed"}};
        j["boundaries"]["right"] = {{"w_x", "fixed"}};
        j["tied"] = json::array({json::array({"left", "right"})});
        return j;
      },
      "Hencky, tied sides");
}

// Consistent integration (solver.integration = "consistent"): the test gradients with the
// step start's correction in the static solve as in the implicit step.
TEST(Geostatic, StaticGravitySolveAgreesWithDampedSettlingWithConsistentIntegration) {
  expect_static_agrees_with_damped(
      [](const json& settling) {
        json j = hencky_level_layer(settling);
        j["solver"] = {{"integration", "consistent"}};
        return j;
      },
      "Hencky, consistent integration");
}

// A load step whose Newton cannot converge (one iteration allowed, tolerance 1e-12) is halved
// down to 1/256 of a load step; then the run stops with exit 3 and says so.
TEST(Geostatic, StaticGravitySolveStopsWithExit3WhenALoadStepCannotConverge) {
  json j = hencky_level_layer({{"method", "static"}, {"load_steps", 2}});
  j["solver"] = {{"newton_max_iterations", 1}, {"newton_tolerance", 1e-12}};
  const Scene scene = test::scene_from(j, "level_static_fails");
  const RunResult r = test::run_quiet(scene, test::temp_dir("level_static_fails"));
  std::printf("%s\n", r.message.c_str());
  EXPECT_EQ(r.status, "unstable");
  EXPECT_EQ(r.exit_code, 3);
  EXPECT_NE(r.message.find("geostatic static gravity solve failed at load step 1, load factor 0 "
                           "-> 0.00195312"),
            std::string::npos);
  EXPECT_NE(r.message.find("the load increment is at its floor, 1/256 of a load step "
                           "(initial_state.settling.load_steps = 2)"),
            std::string::npos);
}

namespace {

// A 2 m x 10 m column of lightly overconsolidated Modified Cam-Clay (the clay of
// input/embankment_mcc.json: lambda* = 0.035, kappa* = 0.0035, M = 1.2, G = 18 MPa, OCR = 1.3),
// walls on rollers, fixed impervious base, water table at y = 6 m; K0 and p'_c from the
// defaults: K0 = 1 - sin(phi_cs) = 0.5 with sin(phi_cs) = 3 M / (6 + M).
json cam_clay_column(double ocr) {
  json j = geostatic_scene({{"type", "rectangle"}, {"width", 2}, {"height", 10}, {"spacing", 0.5}},
                           {{"left", {{"u_x", "fixed"}, {"w_x", "fixed"}}},
                            {"right", {{"u_x", "fixed"}, {"w_x", "fixed"}}},
                            {"bottom", {{"u_x", "fixed"}, {"u_y", "fixed"}, {"w_y", "fixed"}}}},
                           6.0);
  j["soil"] = {{"model", "modified_cam_clay"}, {"lambda_star", 0.035},
               {"kappa_star", 0.0035},         {"critical_state_ratio", 1.2},
               {"shear_modulus", 18e6},        {"overconsolidation_ratio", ocr},
               {"solid_density", 2647},        {"porosity", 0.322}};
  j["initial_state"]["settling"]["velocity_tolerance"] = 1e-4;
  return j;
}

constexpr double kClayK0 = 0.5, kClayM = 1.2, kClayTable = 6.0, kClayTop = 10.0;
const double kClayDensity = mixture_density(0.322, kRhoW, 2647);

// sigma'_v of the K0 state at elevation y [Pa, compression positive].
double clay_overburden(double y) {
  return kClayDensity * kG * (kClayTop - y) - kRhoW * kG * std::max(0.0, kClayTable - y);
}

// OCR (p' + q^2 / (M^2 p')) of the K0 stress at elevation y.
double clay_preconsolidation(double y, double ocr) {
  const double vertical = clay_overburden(y);
  const double pressure = (1.0 + 2.0 * kClayK0) * vertical / 3.0, q = (1.0 - kClayK0) * vertical;
  return ocr * (pressure + q * q / (kClayM * kClayM * pressure));
}

struct ClayCheck {
  double worst_vertical = 0.0;    // max |sigma'_v / overburden - 1| of the bands
  double worst_horizontal = 0.0;  // max |sigma'_xx / (K0 overburden) - 1| of the bands
  double worst_zz = 0.0;          // the same for sigma'_zz
  int bands = 0;
};

// sigma' against the K0 state of the overburden, read as volume averages over the horizontal
// bands of height h (single points carry the checkerboard of point integration) whose centre
// is at least `depth` below the top.
ClayCheck check_clay_stress(const Model& m, double spacing, double depth) {
  ClayCheck c;
  const Points& p = m.state.points;
  const int band_count = static_cast<int>(std::ceil(kClayTop / spacing)) + 1;
  std::vector<double> syy(band_count, 0.0), sxx(band_count, 0.0), szz(band_count, 0.0),
      reference(band_count, 0.0);
  for (std::size_t i = 0; i < p.count; ++i) {
    const int band = static_cast<int>(std::floor(p.y[i] / spacing + 0.5));
    syy[band] += p.volume[i] * -p.syy[i];
    sxx[band] += p.volume[i] * -p.sxx[i];
    szz[band] += p.volume[i] * -p.szz[i];
    reference[band] += p.volume[i] * clay_overburden(p.y[i]);
  }
  for (int b = 0; b < band_count; ++b) {
    if (reference[b] == 0.0 || kClayTop - b * spacing < depth) continue;
    c.worst_vertical = std::max(c.worst_vertical, std::abs(syy[b] / reference[b] - 1.0));
    c.worst_horizontal =
        std::max(c.worst_horizontal, std::abs(sxx[b] / (kClayK0 * reference[b]) - 1.0));
    c.worst_zz = std::max(c.worst_zz, std::abs(szz[b] / (kClayK0 * reference[b]) - 1.0));
    ++c.bands;
  }
  return c;
}

}  // namespace

// The geostatic stage with Modified Cam-Clay (docs/decisions/0020): after the settling and the
// reset, sigma'_v = the buoyant / total overburden, sigma'_h = sigma'_zz = K0 sigma'_v within 1%
// in the bands 2.5 m and more below the top; every point that stayed elastic in the settling has
// p'_c = OCR (p' + q^2 / (M^2 p')) of the K0 stress at its place in the mesh (to round-off), and
// the points that yielded are in the top 1.5 m (the checkerboard shear stresses of point
// integration there against a strength p'_c of a few kPa); the elastic metric's reference is the
// settled b^e. Then 0.3 s of the dynamic stage keep it at rest.
TEST(Geostatic, CamClayColumnHasK0StressesTheOcrOfItsStressAndStaysAtRest) {
  const double ocr = 1.3;
  json j = cam_clay_column(ocr);
  j["time"]["end"] = 0.3;
  const Scene scene = test::scene_from(j, "clay_column");
  const Discretisation mesh = discretise(scene.geometry, scene.file);
  const std::string dir = test::temp_dir("clay_column");
  ClayCheck start, end, near_top;
  std::vector<double> preconsolidation;
  double largest_speed = 0.0, largest_excess = 0.0, metric_error = 0.0, elastic_pc_error = 0.0;
  double largest_change = 0.0, lowest_yielded = kClayTop, yielded_metric_error = 0.0;
  int yielded = 0;
  bool first = true;
  const RunResult r = test::run_quiet(scene, dir, [&](const Model& m) {
    const Points& p = m.state.points;
    if (first) {
      start = check_clay_stress(m, 0.5, 2.5);
      near_top = check_clay_stress(m, 0.5, 0.75);
      preconsolidation = p.preconsolidation;
      for (std::size_t i = 0; i < p.count; ++i) {
        // The elastic metric's reference is the settled b^e: sqrt(b^e).
        const Metric root = square_root(p.be_xx[i], p.be_xy[i], p.be_yy[i]);
        const double stretch_error = std::max({std::abs(p.reference_stretch_xx[i] - root.xx),
                                               std::abs(p.reference_stretch_yy[i] - root.yy),
                                               std::abs(p.reference_stretch_xy[i] - root.xy)});
        // A yielded point's b^e moves a little in the first stress update (f = I) of the
        // dynamic stage: the reset keeps its Cauchy stress tau / J with p'_c unchanged, and
        // where the settling compacted it (J < 1) that lies outside its yield surface, f =
        // p' p'_c (1 - J) / J^2, which the first return takes back.
        (p.plastic_strain[i] > 0.0 ? yielded_metric_error : metric_error) = std::max(
            p.plastic_strain[i] > 0.0 ? yielded_metric_error : metric_error, stretch_error);
        if (p.plastic_strain[i] > 0.0) {
          ++yielded;
          lowest_yielded = std::min(lowest_yielded, mesh.point_y[i]);
          continue;
        }
        const double expected = clay_preconsolidation(mesh.point_y[i], ocr);
        elastic_pc_error =
            std::max(elastic_pc_error, std::abs(p.preconsolidation[i] / expected - 1.0));
      }
    }
    first = false;
    largest_speed = std::max(largest_speed, max_speed(m));
    for (std::size_t i = 0; i < p.count; ++i) {
      largest_excess = std::max(largest_excess, std::abs(p.pore_pressure[i] - p.pore_pressure0[i]));
      largest_change =
          std::max(largest_change, std::abs(p.preconsolidation[i] / preconsolidation[i] - 1.0));
    }
    end = check_clay_stress(m, 0.5, 2.5);
  });
  ASSERT_EQ(r.status, "completed") << r.message;
  const json s = test::read_json(dir + "/summary.json")["initial_state"];
  std::printf(
      "clay column: settled in %d steps, %.3f s, max |v| %.2e m/s; %d bands from 2.5 m deep: "
      "sigma'_v %.2e, sigma'_xx %.2e, sigma'_zz %.2e (from 0.75 m: %.2e, %.2e); p'_c of the "
      "elastic points %.2e, %d yielded, the lowest at y = %.3f m; metric %.1e (yielded points "
      "%.1e); after 0.3 s: max "
      "|v| %.2e m/s, max |p - p0| %.3g Pa, sigma'_v %.2e, largest p'_c change %.2e\n",
      s["settling_steps"].get<int>(), s["settling_time"].get<double>(),
      s["max_velocity"].get<double>(), start.bands, start.worst_vertical, start.worst_horizontal,
      start.worst_zz, near_top.worst_vertical, near_top.worst_horizontal, elastic_pc_error, yielded,
      lowest_yielded, metric_error, yielded_metric_error, largest_speed, largest_excess,
      end.worst_vertical, largest_change);
  EXPECT_TRUE(s["converged"].get<bool>());
  EXPECT_NEAR(s["K0"].get<double>(), kClayK0, 1e-15);
  EXPECT_GE(start.bands, 15);
  EXPECT_LE(start.worst_vertical, 0.01);
  EXPECT_LE(start.worst_horizontal, 0.01);
  EXPECT_LE(start.worst_zz, 0.01);
  EXPECT_LE(elastic_pc_error, 1e-12);
  EXPECT_GT(static_cast<int>(mesh.point_y.size()) - yielded, 100);
  EXPECT_GT(lowest_yielded, kClayTop - 1.5);
  EXPECT_LE(metric_error, 1e-12);
  EXPECT_LE(yielded_metric_error, 1e-6);
  EXPECT_LT(largest_speed, 1e-3);
  EXPECT_LT(largest_excess, 3e-3 * kRhoW * kG * kClayTable);
  EXPECT_LE(end.worst_vertical, 0.01);
  EXPECT_LT(largest_change, 1e-3);
}
