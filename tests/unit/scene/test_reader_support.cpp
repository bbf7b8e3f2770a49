// The reader's key bookkeeping, typed values and range checks (scene/reader_support.cpp): an
// unknown key is named with the allowed ones and a "did you mean" suggestion, a missing required
// key and a value of the wrong type are named, a non-positive quantity and an unknown enum
// string say what is allowed; and the helpers themselves: number formats, the quoted excerpt of
// a long value, suggestions by edit distance, identifiers, integers.
#include <gtest/gtest.h>

#include <climits>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/reader_support.hpp"
#include "scene/scene.hpp"
#include "support/scene_errors.hpp"

using nlohmann::json;
using otm::test::expect_error_at;
using otm::test::has;
using otm::test::probed_column_scene;

TEST(SceneErrors, UnknownKeys) {
  json j = probed_column_scene();
  j["soil"]["porosty"] = 0.3;
  expect_error_at(j, "soil.porosty", "unknown key; allowed keys: model, young_modulus");
  expect_error_at(j, "soil.porosty", "did you mean \"porosity\"?");
  j = probed_column_scene();
  j["gravty"] = {0, -9.81};
  expect_error_at(j, "gravty", "unknown key");
  j = probed_column_scene();
  j["loads"][0]["tractoin"] = {0, 1};
  expect_error_at(j, "loads.0.tractoin", "unknown key");
  j = probed_column_scene();
  j["output"]["probes"][1]["point"] = {0, 0};  // a reaction probe has no point
  expect_error_at(j, "output.probes.1.point",
                  "unknown key; allowed keys for field \"reaction\": name, field, boundary");
  j = probed_column_scene();
  j["geometry"]["vertices"] = {{0, 0}, {1, 0}, {1, 1}};  // not a rectangle key
  expect_error_at(j, "geometry.vertices", "unknown key");
  j = probed_column_scene();
  j["loads"][0]["time_function"] = {{"type", "harmonic"}, {"frequency", 1}, {"duration", 1}};
  expect_error_at(j, "loads.0.time_function.duration", "unknown key");
  j = probed_column_scene();
  j["boundaries"]["bottom"]["ux"] = "fixed";
  expect_error_at(j, "boundaries.bottom.ux", "did you mean \"u_x\"?");
}

TEST(SceneErrors, MissingRequiredKeys) {
  for (const std::string key : {"geometry", "soil", "time"}) {  // "water" is optional (dry)
    json j = probed_column_scene();
    j.erase(key);
    expect_error_at(j, key, "missing required key");
  }
  const std::vector<std::pair<std::string, std::string>> nested = {
      {"geometry", "spacing"},   {"geometry", "width"},     {"geometry", "type"},
      {"soil", "model"},         {"soil", "solid_density"}, {"soil", "porosity"},
      {"water", "bulk_modulus"}, {"water", "permeability"}, {"time", "end"}};
  for (const auto& [block, key] : nested) {
    json j = probed_column_scene();
    j[block].erase(key);
    expect_error_at(j, block + "." + key, "missing required key");
  }
  json j = probed_column_scene();
  j["loads"][0].erase("boundary");
  expect_error_at(j, "loads.0.boundary", "missing required key");
  j = probed_column_scene();
  j["output"]["probes"][0].erase("point");
  expect_error_at(j, "output.probes.0.point", "missing required key");
  j = probed_column_scene();
  j["boundaries"]["bottom"]["u_y"] = {{"time_function", {{"type", "constant"}}}};
  expect_error_at(j, "boundaries.bottom.u_y.velocity", "missing required key");
}

TEST(SceneErrors, WrongTypes) {
  json j = probed_column_scene();
  j["soil"]["porosity"] = "0.3";
  expect_error_at(j, "soil.porosity", "\"0.3\" is a string; expected a number");
  j = probed_column_scene();
  j["gravity"] = 9.81;
  expect_error_at(j, "gravity", "is a number; expected an array [x, y]");
  j = probed_column_scene();
  j["gravity"] = {0, -9.81, 0};
  expect_error_at(j, "gravity", "has 3 entries; expected [x, y]");
  j = probed_column_scene();
  j["loads"][0]["traction"] = {0, "x"};
  expect_error_at(j, "loads.0.traction.1", "expected a number");
  j = probed_column_scene();
  j["output"]["vtu"] = 1;
  expect_error_at(j, "output.vtu", "expected true or false");
  j = probed_column_scene();
  j["soil"] = {1, 2};
  expect_error_at(j, "soil", "is an array; expected an object");
  j = probed_column_scene();
  j["time"]["max_steps"] = 10.5;
  expect_error_at(j, "time.max_steps", "is not an integer");
  expect_error_at(json::array(), "(top level)", "expected an object");
}

TEST(SceneErrors, NonPositiveQuantities) {
  const std::vector<std::pair<std::string, std::string>> keys = {{"soil", "young_modulus"},
                                                                 {"soil", "solid_density"},
                                                                 {"soil", "grain_bulk_modulus"},
                                                                 {"water", "bulk_modulus"},
                                                                 {"water", "density"},
                                                                 {"water", "permeability"},
                                                                 {"geometry", "spacing"},
                                                                 {"geometry", "width"},
                                                                 {"geometry", "height"},
                                                                 {"time", "end"},
                                                                 {"time", "dt"},
                                                                 {"lme", "gamma"},
                                                                 {"lme", "skin"},
                                                                 {"output", "interval"}};
  for (const auto& [block, key] : keys) {
    for (const double value : {0.0, -1.0}) {
      json j = probed_column_scene();
      j[block][key] = value;
      expect_error_at(j, block + "." + key, "is out of range; allowed " + key + " > 0");
    }
  }
  json j = probed_column_scene();
  j["soil"].erase("young_modulus");
  j["soil"]["bulk_modulus"] = -1e6;
  expect_error_at(j, "soil.bulk_modulus", "allowed bulk_modulus > 0");
}

TEST(SceneErrors, UnknownEnumStrings) {
  json j = probed_column_scene();
  j["soil"]["model"] = "hencki";
  expect_error_at(j, "soil.model",
                  "\"hencki\" is not a known model; allowed \"hencky\", "
                  "\"neo_hookean_compaction\", \"hencky_cauchy\", \"drucker_prager\", "
                  "\"modified_cam_clay\"; did you mean \"hencky\"?");
  j = probed_column_scene();
  j["geometry"]["type"] = "circle";
  expect_error_at(j, "geometry.type", "is not a known type");
  j = probed_column_scene();
  j["loads"][0]["time_function"] = {{"type", "step"}};
  expect_error_at(j, "loads.0.time_function.type", "allowed \"constant\", \"ramp\"");
  j = probed_column_scene();
  j["lme"] = {{"search", "octree"}};
  expect_error_at(j, "lme.search", "allowed \"cell_list\", \"kd_tree\"");
  j = probed_column_scene();
  j["solver"] = {{"drag", "implicit"}};
  expect_error_at(j, "solver.drag", "allowed \"explicit\", \"trapezoidal\", \"backward_euler\"");
  j = probed_column_scene();
  j["solver"] = {{"pressure_smoothing", "bbar"}};
  expect_error_at(j, "solver.pressure_smoothing", "allowed \"none\", \"nodal\"");
  j = probed_column_scene();
  j["boundaries"]["bottom"]["u_y"] = "fixd";
  expect_error_at(j, "boundaries.bottom.u_y", "did you mean \"fixed\"?");
  j = probed_column_scene();
  j["boundaries"]["bottom"]["u_y"] = 0;
  expect_error_at(j, "boundaries.bottom.u_y", "expected \"free\", \"fixed\" or {\"velocity\"");
}

// ---------------------------------------------------------------------------------------------
// The helpers themselves.

namespace reader = otm::scene_reader;

TEST(ReaderSupport, NumbersAndValuesAsMessagesQuoteThem) {
  EXPECT_EQ(reader::fmt(0.1), "0.1");
  EXPECT_EQ(reader::fmt(1e9), "1000000000");
  EXPECT_EQ(reader::fmt(-2.5e-300), "-2.5e-300");
  EXPECT_EQ(reader::fmt6(13.815510557964274), "13.8155");
  EXPECT_EQ(reader::fmt6(1e9), "1e+09");
  EXPECT_EQ(reader::show(json::parse(R"({"a": [1, 2.5], "b": "x"})")), R"({"a":[1,2.5],"b":"x"})");
  // A long value: its beginning and "...", at most 80 characters.
  const std::string array = reader::show(json(std::vector<int>(10000, 7)));
  EXPECT_EQ(array.size(), otm::kMaxExcerpt);
  EXPECT_EQ(array.rfind("[7,7,7,", 0), 0u);
  EXPECT_EQ(array.substr(array.size() - 3), "...");
  const std::string text = reader::show(json(std::string(500, 'z')));
  EXPECT_EQ(text.size(), otm::kMaxExcerpt);
  EXPECT_EQ(text.rfind("\"zzz", 0), 0u);
  EXPECT_EQ(reader::quoted_list({"a", "b"}), "\"a\", \"b\"");
  EXPECT_EQ(reader::plain_list({"a", "b", "c"}), "a, b, c");
  EXPECT_EQ(reader::described_type(json::object()), "an object");
  EXPECT_EQ(reader::described_type(json::array()), "an array");
  EXPECT_EQ(reader::described_type(json("s")), "a string");
  EXPECT_EQ(reader::described_type(json(true)), "a boolean");
  EXPECT_EQ(reader::described_type(json(nullptr)), "null");
  EXPECT_EQ(reader::described_type(json(3)), "a number");
}

TEST(ReaderSupport, SuggestionsByEditDistanceAndIdentifiers) {
  const std::vector<std::string> allowed = {"porosity", "solid_density", "model"};
  EXPECT_EQ(reader::suggestion("porosty", allowed), "; did you mean \"porosity\"?");
  EXPECT_EQ(reader::suggestion("modle", allowed), "; did you mean \"model\"?");
  EXPECT_EQ(reader::suggestion("density", allowed), "");  // 6 edits from solid_density
  EXPECT_EQ(reader::suggestion("xyz", allowed), "");
  EXPECT_EQ(reader::suggestion("porosity", allowed), "; did you mean \"porosity\"?");
  EXPECT_TRUE(reader::is_identifier("p_base2"));
  for (const char* bad : {"", "a b", "p.x", "p-x", "é"}) EXPECT_FALSE(reader::is_identifier(bad));
}

TEST(ReaderSupport, TypedValuesAndTheirFailures) {
  const std::string file = "f.json";
  const reader::Loc loc = reader::Loc(file, "", "") / "time" / "max_steps";
  EXPECT_EQ(loc.path(), "time.max_steps");
  EXPECT_EQ(loc.name(), "max_steps");
  EXPECT_EQ((reader::Loc(file, "", "") / "loads" / 2).path(), "loads.2");
  EXPECT_EQ(reader::to_integer(json(1e6), loc), 1000000);
  EXPECT_EQ(reader::to_integer(json(-7), loc), -7);
  const auto message = [](auto f) {
    try {
      f();
    } catch (const otm::SceneError& e) {
      return std::string(e.what());
    }
    ADD_FAILURE() << "no SceneError";
    return std::string();
  };
  EXPECT_EQ(message([&] { reader::to_integer(json(2.5), loc); }),
            "f.json: time.max_steps: 2.5 is not an integer");
  EXPECT_EQ(message([&] { reader::to_integer(json(ULONG_MAX), loc); }),
            "f.json: time.max_steps: 18446744073709551615 is too large; expected an integer");
  EXPECT_EQ(message([&] { reader::to_number(json("1"), loc); }),
            "f.json: time.max_steps: \"1\" is a string; expected a number");
  EXPECT_EQ(message([&] {
              reader::to_point(json::array({1, 2, 3}), loc);
            }),
            "f.json: time.max_steps: [1,2,3] has 3 entries; expected [x, y]");
  EXPECT_EQ(message([&] { reader::check_open(1.0, loc, 0.0, 1.0); }),
            "f.json: time.max_steps: 1 is out of range; allowed 0 < max_steps < 1");
  EXPECT_EQ(message([&] { reader::check_at_least(0, loc, 1); }),
            "f.json: time.max_steps: 0 is out of range; allowed an integer max_steps >= 1");
  EXPECT_EQ(message([&] { reader::Loc(file, "", "").fail("expected an object"); }),
            "f.json: (top level): expected an object");
}

// Obj: unknown keys are refused when it is made; a key read but not declared, or accepted but
// never read, is the reader's own bug (std::logic_error), not the scene's.
TEST(ReaderSupport, ObjectsDeclareTheirKeys) {
  const std::string file = "f.json";
  const reader::Loc loc = reader::Loc(file, "", "") / "water";
  const json j = {{"bulk_modulus", 2e9}, {"density", nullptr}};
  reader::Obj o(j, loc, {"bulk_modulus", "density", "permeability"});
  EXPECT_EQ(o.number("bulk_modulus"), 2e9);
  EXPECT_EQ(o.find("density"), nullptr);  // null is "not given"
  EXPECT_EQ(o.number_or("permeability", 1e-4), 1e-4);
  EXPECT_NO_THROW(o.finish());
  EXPECT_THROW(o.find("viscosity"), std::logic_error);
  reader::Obj unread(j, loc, {"bulk_modulus", "density"});
  EXPECT_THROW(unread.finish(), std::logic_error);
  EXPECT_THROW(static_cast<void>(reader::Obj(j, loc, {"bulk_modulus"})), otm::SceneError);
  EXPECT_THROW(static_cast<void>(reader::Obj(json::array(), loc, {"bulk_modulus"})),
               otm::SceneError);
  const json empty = json::object();  // Obj keeps a reference to its value
  reader::Obj missing(empty, loc, {"bulk_modulus"});
  EXPECT_THROW(missing.get("bulk_modulus"), otm::SceneError);
}
