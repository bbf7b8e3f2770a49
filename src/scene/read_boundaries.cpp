// The boundaries, tied and loads blocks: what is prescribed on the named boundaries of the body.
#include <algorithm>
#include <array>
#include <cstddef>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "scene/block_readers.hpp"

namespace otm::scene_reader {

void check_boundary(const std::string& name, const Loc& loc, const Body& body) {
  if (!body.known) return;  // mesh file: names are checked after meshing
  const auto& names = body.boundary_names;
  if (std::find(names.begin(), names.end(), name) == names.end())
    loc.fail(json(name), "is not a boundary of " + body.description + "; allowed " +
                             quoted_list(names) + suggestion(name, names));
}

namespace {

ComponentBC parse_component(const json& j, const Loc& loc) {
  ComponentBC c;
  const std::string allowed = "\"free\", \"fixed\" or {\"velocity\": v, \"time_function\": ...}";
  if (j.is_string()) {
    const auto& kind = j.get_ref<const std::string&>();
    if (kind == "free") return c;
    c.kind = ComponentBC::Kind::fixed;
    if (kind == "fixed") return c;
    loc.fail(
        j, "is not a boundary condition; allowed " + allowed + suggestion(kind, {"free", "fixed"}));
  }
  if (!j.is_object()) wrong_type(j, loc, allowed);
  Obj o(j, loc, {"velocity", "time_function"});
  c.kind = ComponentBC::Kind::velocity;
  c.velocity = o.number("velocity");
  c.time_function = optional_time_function(o);
  o.finish();
  return c;
}

}  // namespace

std::map<std::string, BoundarySpec> parse_boundaries(const json& j, const Loc& loc,
                                                     const Body& body, bool has_water) {
  if (!j.is_object()) not_an_object(j, loc);
  static const std::vector<std::string> kDofs = {"u_x", "u_y", "w_x", "w_y"};
  std::map<std::string, BoundarySpec> out;
  for (auto it = j.begin(); it != j.end(); ++it) {
    const Loc bloc = loc / it.key();
    if (body.known && std::find(body.boundary_names.begin(), body.boundary_names.end(), it.key()) ==
                          body.boundary_names.end())
      bloc.fail("unknown boundary; allowed boundaries of " + body.description + ": " +
                plain_list(body.boundary_names) + suggestion(it.key(), body.boundary_names));
    Obj o(it.value(), bloc, {"u_x", "u_y", "w_x", "w_y", "pore_pressure", "absorbing"});
    if (!has_water) {  // a dry scene has no w unknowns and no pore pressure
      for (const char* key : {"w_x", "w_y", "pore_pressure"})
        if (const json* v = o.find(key))
          o.at(key).fail(*v,
                         "is not allowed in a dry scene (no \"water\" block); allowed keys: u_x, "
                         "u_y");
    }
    BoundarySpec spec;
    for (std::size_t d = 0; d < kDofs.size(); ++d)
      if (const json* v = o.find(kDofs[d])) spec.dof[d] = parse_component(*v, o.at(kDofs[d]));
    spec.pore_pressure = o.optional_number("pore_pressure");
    if (const json* v = o.find("absorbing")) spec.absorbing = to_bool(*v, o.at("absorbing"));
    o.finish();
    out[it.key()] = spec;
  }
  return out;
}

// "tied": [["left", "right"], ...]: pairs of two different boundaries, each boundary in one
// pair at most (the node-by-node matching is checked after meshing, in build_model).
std::vector<std::array<std::string, 2>> parse_tied(const json& j, const Loc& loc,
                                                   const Body& body) {
  if (!j.is_array()) wrong_type(j, loc, "an array of boundary pairs [[\"left\", \"right\"]]");
  std::vector<std::array<std::string, 2>> pairs;
  std::set<std::string> used;
  for (std::size_t i = 0; i < j.size(); ++i) {
    const Loc ploc = loc / i;
    if (!j[i].is_array() || j[i].size() != 2)
      ploc.fail(j[i], "is not a pair; allowed [\"first_boundary\", \"second_boundary\"]");
    std::array<std::string, 2> pair;
    for (std::size_t k = 0; k < 2; ++k) {
      pair[k] = to_str(j[i][k], ploc / k);
      check_boundary(pair[k], ploc / k, body);
      if (!used.insert(pair[k]).second)
        (ploc / k).fail(json(pair[k]), "is tied twice; allowed each boundary in one pair");
    }
    pairs.push_back(pair);
  }
  return pairs;
}

std::vector<LoadSpec> parse_loads(const json& j, const Loc& loc, const Body& body) {
  if (!j.is_array()) wrong_type(j, loc, "an array of loads");
  std::vector<LoadSpec> loads;
  for (std::size_t i = 0; i < j.size(); ++i) {
    Obj o(j[i], loc / i, {"boundary", "traction", "time_function"});
    LoadSpec load;
    load.boundary = o.str("boundary");
    check_boundary(load.boundary, o.at("boundary"), body);
    load.traction = o.point("traction");
    load.time_function = optional_time_function(o);
    o.finish();
    loads.push_back(load);
  }
  return loads;
}

}  // namespace otm::scene_reader
