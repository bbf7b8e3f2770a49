// The scene reader as a whole (scene/scene.cpp): an example scene and the defaults of every
// block, all optional blocks, range checks across the blocks, the implicit scheme's
// requirements, the resolved scene a checkpoint holds, the dry scene, and control characters
// escaped in messages.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/fields.hpp"
#include "scene/scene.hpp"
#include "support/input_edges.hpp"
#include "support/scene_errors.hpp"
#include "support/scratch_directory.hpp"

using nlohmann::json;
using otm::Scene;
using otm::SceneError;
using otm::test::column_scene;
using otm::test::expect_error_at;
using otm::test::expect_exit_2;
using otm::test::expect_near_rel;
using otm::test::expect_one_line_naming;
using otm::test::has;
using otm::test::kSceneFile;
using otm::test::parse;
using otm::test::probed_column_scene;
using otm::test::rejection;
using otm::test::write;

namespace fs = std::filesystem;

TEST(SceneParse, TerzaghiExample) {
  const std::string path = std::string(OTMSOIL_SOURCE_DIR) + "/input/terzaghi.json";
  const Scene s = otm::load_scene(path);
  EXPECT_EQ(s.file, path);
  EXPECT_EQ(s.name, "terzaghi");
  EXPECT_EQ(s.geometry.type, otm::GeometrySpec::Type::rectangle);
  EXPECT_DOUBLE_EQ(s.geometry.width, 0.1);
  EXPECT_DOUBLE_EQ(s.geometry.height, 1.0);
  EXPECT_DOUBLE_EQ(s.geometry.spacing, 0.025);
  EXPECT_EQ(s.soil.model, otm::SoilSpec::Model::hencky);
  expect_near_rel(s.soil.shear_modulus, 3.846e6);
  expect_near_rel(s.soil.lame_lambda, 8.333e6 - 2.0 * 3.846e6 / 3.0);
  EXPECT_DOUBLE_EQ(s.soil.solid_density, 2700);
  EXPECT_DOUBLE_EQ(s.soil.porosity, 0.33);
  EXPECT_DOUBLE_EQ(s.soil.grain_bulk_modulus, 1e34);
  EXPECT_DOUBLE_EQ(s.water.bulk_modulus, 5e7);
  EXPECT_DOUBLE_EQ(s.water.density, 1000);
  EXPECT_DOUBLE_EQ(s.water.permeability, 1e-4);
  ASSERT_EQ(s.boundaries.size(), 4u);
  using K = otm::ComponentBC::Kind;
  const auto& left = s.boundaries.at("left");
  EXPECT_EQ(left.dof[otm::kUx].kind, K::fixed);
  EXPECT_EQ(left.dof[otm::kWx].kind, K::fixed);
  EXPECT_EQ(left.dof[otm::kUy].kind, K::free);
  EXPECT_EQ(s.boundaries.at("bottom").dof[otm::kWy].kind, K::fixed);
  EXPECT_FALSE(left.pore_pressure.has_value());
  ASSERT_TRUE(s.boundaries.at("top").pore_pressure.has_value());
  EXPECT_EQ(*s.boundaries.at("top").pore_pressure, 0.0);
  ASSERT_EQ(s.loads.size(), 1u);
  EXPECT_EQ(s.loads[0].boundary, "top");
  EXPECT_DOUBLE_EQ(s.loads[0].traction[1], -1e4);
  EXPECT_EQ(s.loads[0].time_function.type, otm::TimeFunction::Type::half_cosine);
  EXPECT_DOUBLE_EQ(s.loads[0].time_function.duration, 0.08);
  EXPECT_DOUBLE_EQ(s.time.end, 8.0);
  EXPECT_DOUBLE_EQ(s.time.cfl, 0.8);
  EXPECT_FALSE(s.time.dt.has_value());
  EXPECT_DOUBLE_EQ(s.lme.gamma, 1.8);
  EXPECT_EQ(s.output.every, 0);
  EXPECT_DOUBLE_EQ(s.output.interval, 0.25);
  ASSERT_EQ(s.output.probes.size(), 3u);
  EXPECT_EQ(s.output.probes[0].name, "p_base");
  EXPECT_EQ(s.output.probes[0].field, "pore_pressure");
  EXPECT_DOUBLE_EQ(s.output.probes[1].point[1], 1.0);
  EXPECT_EQ(s.output.probes[2].field, "reaction");
  EXPECT_EQ(s.output.probes[2].boundary, "bottom");
}

TEST(SceneParse, DefaultsApplied) {
  json j = probed_column_scene();
  j.erase("output");
  const Scene s = parse(j);
  EXPECT_EQ(s.name, "x");
  EXPECT_EQ(s.file, kSceneFile);
  EXPECT_DOUBLE_EQ(s.geometry.origin[0], 0.0);
  EXPECT_DOUBLE_EQ(s.soil.grain_bulk_modulus, 1e34);
  EXPECT_DOUBLE_EQ(s.water.density, 1000.0);
  EXPECT_DOUBLE_EQ(s.gravity[1], 0.0);
  EXPECT_FALSE(s.base_acceleration.has_value());
  EXPECT_DOUBLE_EQ(s.initial_pore_pressure, 0.0);
  EXPECT_EQ(s.loads[0].time_function.type, otm::TimeFunction::Type::constant);
  EXPECT_DOUBLE_EQ(s.time.cfl, 0.5);
  EXPECT_EQ(s.time.critical_dt_every, 100);
  EXPECT_FALSE(s.time.max_steps.has_value());
  EXPECT_DOUBLE_EQ(s.lme.gamma, 1.8);
  EXPECT_DOUBLE_EQ(s.lme.tolerance, 1e-6);
  EXPECT_EQ(s.lme.search, otm::LmeSpec::Search::cell_list);
  EXPECT_DOUBLE_EQ(s.lme.skin, 0.3);
  EXPECT_EQ(s.solver.drag, otm::SolverSpec::Drag::trapezoidal);
  EXPECT_DOUBLE_EQ(s.solver.energy_growth_limit, 10.0);
  EXPECT_EQ(s.solver.pressure_smoothing, otm::SolverSpec::PressureSmoothing::none);
  EXPECT_EQ(s.output.every, 0);
  EXPECT_DOUBLE_EQ(s.output.interval, 1.0 / 50.0);
  EXPECT_TRUE(s.output.vtu);
  EXPECT_EQ(s.output.probe_every, 1);
  EXPECT_TRUE(s.output.probes.empty());
}

TEST(SceneParse, AllOptionalBlocks) {
  json j = probed_column_scene();
  j["gravity"] = {0, -9.81};
  j["base_acceleration"] = json::parse(
      R"({ "amplitude": 2.5, "time_function": { "type": "harmonic", "frequency": 2,
           "phase": 0.5, "ramp_periods": 1 } })");
  j["initial"] = {{"pore_pressure", 1e4}};
  j["geometry"]["origin"] = {-1, 3};
  j["soil"]["model"] = "neo_hookean_compaction";
  j["soil"]["grain_bulk_modulus"] = 3.6e10;
  j["water"]["density"] = 1020;
  j["boundaries"]["left"] = json::parse(
      R"({ "u_x": { "velocity": -0.01, "time_function": { "type": "ramp", "duration": 0.2 } },
           "w_x": "free", "w_y": "fixed", "pore_pressure": 5 })");
  j["time"] = json::parse(R"({ "end": 2, "cfl": 1.1, "dt": 1e-5, "max_steps": 1e6,
                                "critical_dt_every": 10 })");
  j["lme"] = json::parse(R"({ "gamma": 4, "tolerance": 1e-8, "search": "kd_tree", "skin": 0.5 })");
  j["solver"] = json::parse(R"({ "drag": "backward_euler", "energy_growth_limit": 100 })");
  j["output"]["every"] = 20;
  j["output"]["vtu"] = false;
  j["output"]["probe_every"] = 5;
  j["output"]["probes"][0]["point"] = {-1, 3};  // a corner of the moved rectangle
  const Scene s = parse(j);
  EXPECT_DOUBLE_EQ(s.gravity[1], -9.81);
  ASSERT_TRUE(s.base_acceleration.has_value());
  EXPECT_DOUBLE_EQ(s.base_acceleration->amplitude, 2.5);
  const auto& tf = s.base_acceleration->time_function;
  EXPECT_EQ(tf.type, otm::TimeFunction::Type::harmonic);
  EXPECT_DOUBLE_EQ(tf.frequency, 2);
  EXPECT_DOUBLE_EQ(tf.phase, 0.5);
  EXPECT_DOUBLE_EQ(tf.ramp_periods, 1);
  EXPECT_DOUBLE_EQ(s.initial_pore_pressure, 1e4);
  EXPECT_DOUBLE_EQ(s.geometry.origin[0], -1);
  EXPECT_EQ(s.soil.model, otm::SoilSpec::Model::neo_hookean_compaction);
  EXPECT_DOUBLE_EQ(s.soil.grain_bulk_modulus, 3.6e10);
  EXPECT_DOUBLE_EQ(s.water.density, 1020);
  const auto& left = s.boundaries.at("left");
  EXPECT_EQ(left.dof[otm::kUx].kind, otm::ComponentBC::Kind::velocity);
  EXPECT_DOUBLE_EQ(left.dof[otm::kUx].velocity, -0.01);
  EXPECT_EQ(left.dof[otm::kUx].time_function.type, otm::TimeFunction::Type::ramp);
  EXPECT_DOUBLE_EQ(left.dof[otm::kUx].time_function.duration, 0.2);
  EXPECT_EQ(left.dof[otm::kWx].kind, otm::ComponentBC::Kind::free);
  EXPECT_EQ(left.dof[otm::kWy].kind, otm::ComponentBC::Kind::fixed);
  EXPECT_DOUBLE_EQ(*left.pore_pressure, 5);
  EXPECT_DOUBLE_EQ(s.time.cfl, 1.1);
  EXPECT_DOUBLE_EQ(*s.time.dt, 1e-5);
  EXPECT_EQ(*s.time.max_steps, 1000000);
  EXPECT_EQ(s.time.critical_dt_every, 10);
  EXPECT_EQ(s.lme.search, otm::LmeSpec::Search::kd_tree);
  EXPECT_DOUBLE_EQ(s.lme.skin, 0.5);
  EXPECT_EQ(s.solver.drag, otm::SolverSpec::Drag::backward_euler);
  EXPECT_EQ(s.output.every, 20);
  EXPECT_DOUBLE_EQ(s.output.interval, 0.0);
  EXPECT_FALSE(s.output.vtu);
  EXPECT_EQ(s.output.probe_every, 5);
}

TEST(SceneErrors, OtherRanges) {
  for (const double cfl : {0.0, -0.5, 2.5}) {
    json j = probed_column_scene();
    j["time"]["cfl"] = cfl;
    expect_error_at(j, "time.cfl", "allowed 0 < cfl <= 2");
  }
  for (const double tol : {0.0, 1.0, 2.0}) {
    json j = probed_column_scene();
    j["lme"] = {{"tolerance", tol}};
    expect_error_at(j, "lme.tolerance", "allowed 0 < tolerance < 1");
  }
  for (const double ratio : {0.0, 0.9, 1001.0}) {
    json j = probed_column_scene();
    j["lme"] = {{"max_size_ratio", ratio}};
    expect_error_at(j, "lme.max_size_ratio", "allowed 1 <= max_size_ratio <= 1000");
  }
  json j = probed_column_scene();
  j["solver"] = {{"energy_growth_limit", 1.0}};
  expect_error_at(j, "solver.energy_growth_limit", "allowed energy_growth_limit > 1");
  for (const std::string key : {"max_steps", "critical_dt_every"}) {
    for (const int value : {0, -3}) {
      j = probed_column_scene();
      j["time"][key] = value;
      expect_error_at(j, "time." + key, "allowed an integer " + key + " >= 1");
    }
  }
  for (const std::string key : {"every", "probe_every"}) {
    j = probed_column_scene();
    j["output"][key] = 0;
    expect_error_at(j, "output." + key, "allowed an integer " + key + " >= 1");
  }
  j = probed_column_scene();
  j["loads"][0]["time_function"] = {{"type", "harmonic"}, {"frequency", 1}, {"ramp_periods", -1}};
  expect_error_at(j, "loads.0.time_function.ramp_periods", "allowed ramp_periods >= 0");
}

// solver.scheme = "implicit" needs time.dt and refuses what the implicit scheme does not model
// yet, naming the key; tied and absorbing boundaries it takes.
TEST(SceneErrors, ImplicitSchemeRequirements) {
  json j = probed_column_scene();
  j["solver"]["scheme"] = "implicit";
  j["time"].erase("dt");
  expect_error_at(j, "time.dt", "missing required key with solver.scheme = \"implicit\"");
  j["time"]["dt"] = 0.01;
  json smoothing = j;
  smoothing["solver"]["pressure_smoothing"] = "nodal";
  expect_error_at(smoothing, "solver.pressure_smoothing", "couples nodes two supports apart");
  json volume = j;
  volume["solver"]["volume_smoothing"] = "nodal";
  expect_error_at(volume, "solver.volume_smoothing", "couples nodes two supports apart");
  volume["solver"]["scheme"] = "explicit";
  EXPECT_EQ(otm::parse_scene(volume.dump(), "scene.json").solver.volume_smoothing,
            otm::SolverSpec::VolumeSmoothing::nodal);
  // Mass damping is in the implicit residual and tangent.
  json damping = j;
  damping["solver"]["mass_damping"] = 2.0;
  EXPECT_EQ(otm::parse_scene(damping.dump(), "scene.json").solver.mass_damping, 2.0);
  json beta = j;
  beta["solver"]["newmark_gamma"] = 0.6;
  beta["solver"]["newmark_beta"] = 0.2;
  expect_error_at(beta, "solver.newmark_beta", "newmark_gamma / 2 <= newmark_beta");
  const otm::Scene ok = otm::parse_scene(j.dump(), "scene.json");
  EXPECT_EQ(ok.solver.scheme, otm::SolverSpec::Scheme::implicit);
  EXPECT_EQ(ok.solver.newmark_beta, 0.25);
  json damped = j;
  damped["solver"]["newmark_gamma"] = 0.6;
  EXPECT_DOUBLE_EQ(otm::parse_scene(damped.dump(), "scene.json").solver.newmark_beta, 0.3025);
  // Tied sides and absorbing boundaries are in the implicit scheme's matrix.
  json boundaries = j;
  boundaries["tied"] = json::array({json::array({"left", "right"})});
  boundaries["boundaries"]["bottom"]["absorbing"] = true;
  const otm::Scene tied = otm::parse_scene(boundaries.dump(), "scene.json");
  EXPECT_EQ(tied.tied.size(), 1u);
  EXPECT_TRUE(tied.boundaries.at("bottom").absorbing);
}

// The resolved scene a checkpoint holds reads back as the same scene, and the files it reads
// are listed.
TEST(SceneParse, ResolvedJsonReadsBackTheSameScene) {
  json j = probed_column_scene();
  const otm::Scene first =
      otm::parse_scene(j.dump(), "scene.json", {"time.end=0.7", "lme.gamma=2.5"});
  const otm::Scene again = otm::parse_scene(first.resolved_json, "scene.json");
  EXPECT_EQ(again.time.end, 0.7);
  EXPECT_EQ(again.lme.gamma, 2.5);
  EXPECT_EQ(again.resolved_json, first.resolved_json);
  EXPECT_TRUE(first.input_files.empty());
}

// No "water" block: a dry single-phase scene; w conditions and pore pressures are rejected.
TEST(SceneDry, WithoutWaterTheSceneIsDry) {
  json j = probed_column_scene();
  EXPECT_TRUE(parse(j).has_water);
  j.erase("water");
  const Scene s = parse(j);
  EXPECT_FALSE(s.has_water);
  EXPECT_FALSE(parse(probed_column_scene(), {"water=null"}).has_water);
}

// 10. Control characters in keys, file names and record lines were echoed raw.
TEST(InputEdges, ControlCharactersAreEscaped) {
  std::string text = column_scene().dump();
  text.replace(text.find("\"porosity\""), 10, "\"poro\\nsity\\u0000x\"");
  const std::string m = rejection(text, "soil.poro\\nsity\\x00x: unknown key");
  EXPECT_TRUE(has(m, "did you mean \"porosity\"?")) << m;  // the NUL did not cut it short
  const fs::path dir = otm::test::scratch_directory();
  write(dir / "motion.txt", "0 0\n0.1 1\x01\n");
  json record = column_scene();
  record["base_acceleration"] = {{"amplitude", 1},
                                 {"time_function", {{"type", "record"}, {"file", "motion.txt"}}}};
  const std::string path = write(dir / "record.json", record.dump());
  try {
    otm::load_scene(path);
    ADD_FAILURE() << "a record line with a control character accepted";
  } catch (const SceneError& e) {
    expect_one_line_naming(e.what(), path, "line 2: value \"1\\x01\" is not a finite number");
  }
  const std::string odd = write(dir / "a\nb.json", "{\"geometry\": 1}");
  expect_exit_2("check '" + odd + "'", (dir / "a\\nb.json").string(), "geometry");
  EXPECT_EQ(otm::escape_control_characters(std::string("a\tb\rc\x7f\0d", 8)),
            "a\\tb\\rc\\x7f\\x00d");
}
