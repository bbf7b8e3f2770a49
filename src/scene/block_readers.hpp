// Internal to the scene reader: one reader per block of the scene (input/README.md), called by
// build_scene (scene.cpp). Each reads the block's JSON value `j` at `loc` and throws SceneError
// on bad input; those that check boundary names or probe points take the Body that the geometry
// reader returns.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "physics/time_function.hpp"
#include "scene/reader_support.hpp"
#include "scene/scene.hpp"

namespace otm::scene_reader {

// The body outline (counter-clockwise) and its boundary names, for the checks on boundary
// names and probe points. A mesh file is only read by the mesher, so both stay unknown.
struct Body {
  bool known = false;
  std::vector<Point> outline;
  std::vector<std::string> boundary_names;
  std::string description;
};

// Inside or on the boundary (within a tolerance relative to the body size).
bool contains(const std::vector<Point>& outline, const Point& p);

// read_geometry.cpp: fills `g`; a mesh file path is resolved against `scene_file`'s folder.
Body parse_geometry(const json& j, const Loc& loc, const std::string& scene_file, GeometrySpec& g);

// read_time.cpp
TimeFunction parse_time_function(const json& j, const Loc& loc);
TimeFunction optional_time_function(Obj& o);  // o's key "time_function", else constant
TimeSpec parse_time(const json& j, const Loc& loc);

// read_soil.cpp, read_water.cpp
SoilSpec parse_soil(const json& j, const Loc& loc);
WaterSpec parse_water(const json& j, const Loc& loc);

// read_boundaries.cpp. check_boundary fails unless `name` is a boundary of a known body.
void check_boundary(const std::string& name, const Loc& loc, const Body& body);
std::map<std::string, BoundarySpec> parse_boundaries(const json& j, const Loc& loc,
                                                     const Body& body, bool has_water);
std::vector<std::array<std::string, 2>> parse_tied(const json& j, const Loc& loc, const Body& body);
std::vector<LoadSpec> parse_loads(const json& j, const Loc& loc, const Body& body);

// read_lme.cpp, read_solver.cpp
LmeSpec parse_lme(const json& j, const Loc& loc);
SolverSpec parse_solver(const json& j, const Loc& loc);

// read_output.cpp: `j` is nullptr when the scene has no "output" block (defaults).
OutputSpec parse_output(const json* j, const Loc& loc, const Body& body, double end_time);

// read_initial_state.cpp: checks against the blocks read before (soil, water, gravity) and
// whether the scene has the key "initial".
GeostaticSpec parse_initial_state(const json& j, const Loc& loc, const Scene& s, bool has_initial);
// "initial": {"effective_stress": [sxx, syy, szz]} (Pa, tension positive): needs a state-based
// soil model. Whether the stress lies inside the yield surface is checked where the material is
// built (step/model.cpp).
// soil.model "modified_cam_clay" needs initial.effective_stress (at stress_loc), with a
// compressive mean stress inside the yield surface of p'_c0, or the geostatic stage (read
// before) on a body whose outline is known, whose K0 stress at the base a uniform p'_c0 must
// hold inside the yield surface. Sets soil.lame_lambda to the initial tangent's,
// p'_0 / kappa* - 2 G / 3 (p'_0 the uniform start's or that at the base), and with an OCR
// soil.reference_pressure (and a uniform start's p'_c0).
void check_cam_clay_start(Scene& s, const Body& body, const Loc& stress_loc, const Loc& soil_loc,
                          const Loc& state_loc);
std::array<double, 3> parse_initial_effective_stress(const json& j, const Loc& loc,
                                                     SoilSpec::Model model);

}  // namespace otm::scene_reader
