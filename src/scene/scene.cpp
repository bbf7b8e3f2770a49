// Scene reader: JSON (with comments) -> --set overrides -> validated Scene.
// Every object declares its allowed keys before it is read, so a typo is reported as an
// unknown key instead of being ignored; every message is one line naming file and key path.
// The text and overrides are checked in json_text.cpp, each block is read in its read_*.cpp
// (block_readers.hpp), with the helpers of reader_support.hpp.
#include "scene/scene.hpp"

#include <filesystem>
#include <nlohmann/json.hpp>

#include "physics/mixture.hpp"
#include "scene/block_readers.hpp"
#include "scene/derived.hpp"
#include "scene/input_file.hpp"
#include "scene/json_text.hpp"
#include "scene/reader_support.hpp"

namespace otm {

std::string escape_control_characters(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte != 0x7f) {
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\r') {
      out += "\\r";
    } else if (c == '\t') {
      out += "\\t";
    } else {
      static const char kHex[] = "0123456789abcdef";
      out += {'\\', 'x', kHex[byte >> 4], kHex[byte & 0xf]};
    }
  }
  return out;
}

std::string excerpt(const std::string& text) {
  if (text.size() <= kMaxExcerpt) return text;
  std::size_t cut = kMaxExcerpt - 3;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut) + "...";
}

namespace scene_reader {
namespace {

// What the implicit scheme does not model is refused, naming the key (docs/implicit.md).
void check_implicit(const Scene& s, const Obj& root) {
  const std::string why = " with solver.scheme = \"implicit\"";
  const Loc solver = root.at("solver");
  if (!s.time.dt)
    (root.at("time") / "dt").fail("missing required key" + why + "; allowed a fixed step > 0");
  // The nodal projection makes a point's pressure depend on the increments at the nodes of every
  // point that shares a node with it: its tangent couples nodes two supports apart, outside the
  // node-pair pattern the implicit tangent is assembled in (schemes/implicit/newton.hpp).
  if (s.solver.volume_smoothing == SolverSpec::VolumeSmoothing::nodal)
    (solver / "volume_smoothing")
        .fail("\"nodal\" is not modelled" + why +
              ": like pressure_smoothing = \"nodal\" its tangent couples nodes two supports "
              "apart; allowed \"none\"");
  if (s.solver.pressure_smoothing == SolverSpec::PressureSmoothing::nodal)
    (solver / "pressure_smoothing")
        .fail("\"nodal\" is not modelled" + why +
              ": its tangent couples nodes two supports apart (docs/implicit.md \"What the "
              "implicit scheme refuses\"); allowed \"none\", \"projection\"");
}

// A prescribed velocity whose displacement over the run the node coordinates cannot hold
// (beyond kMaxSpacingsFromOrigin spacings, where they keep no precision) is refused, naming
// its velocity or, for a record, the record file.
void check_prescribed_motion(const Scene& s, const json& scene_json, const Obj& root) {
  static const char* kDofs[] = {"u_x", "u_y", "w_x", "w_y"};
  const double limit = kMaxSpacingsFromOrigin * s.geometry.spacing;
  for (const auto& [name, bc] : s.boundaries) {
    for (int d = 0; d < 4; ++d) {
      const ComponentBC& c = bc.dof[d];
      if (c.kind != ComponentBC::Kind::velocity) continue;
      const TimeFunction& f = c.time_function;
      double peak = 1.0;  // the largest |f(t)|: 1 but for a record
      if (f.type == TimeFunction::Type::record) {
        peak = 0.0;
        for (const double v : f.values) peak = std::max(peak, std::abs(v));
      }
      const double displacement = std::abs(c.velocity) * peak * s.time.end;
      if (displacement <= limit) continue;
      const Loc dof = root.at("boundaries") / name / kDofs[d];
      const std::string reach = " gives a displacement of up to " + fmt(displacement, 6) +
                                " m over time.end = " + fmt(s.time.end, 6) +
                                " s; allowed a prescribed motion within " +
                                fmt(kMaxSpacingsFromOrigin, 6) + " spacings (" + fmt(limit, 6) +
                                " m), where node positions keep their precision";
      if (f.type != TimeFunction::Type::record)
        (dof / "velocity").fail(fmt(c.velocity) + " m/s" + reach);
      const json& record = scene_json.at("boundaries").at(name).at(kDofs[d]).at("time_function");
      (dof / "time_function" / "file")
          .fail(record.at("file"), "(largest |value| " + fmt(peak, 6) + ") with velocity " +
                                       fmt(c.velocity) + " m/s" + reach);
    }
  }
}

Scene build_scene(const json& root, const std::string& file) {
  Obj o(root, Loc(file, "", ""),
        {"geometry", "soil", "water", "gravity", "base_acceleration", "initial", "initial_state",
         "boundaries", "tied", "loads", "time", "lme", "solver", "output"});
  Scene s;
  s.file = file;
  s.name = std::filesystem::path(file).stem().string();
  const Body body = parse_geometry(o.get("geometry"), o.at("geometry"), file, s.geometry);
  s.soil = parse_soil(o.get("soil"), o.at("soil"));
  if (const json* v = o.find("water"))
    s.water = parse_water(*v, o.at("water"));
  else
    s.has_water = false;
  if (o.find("gravity")) s.gravity = o.point("gravity");
  if (const json* v = o.find("base_acceleration")) {
    Obj b(*v, o.at("base_acceleration"), {"amplitude", "time_function"});
    BaseAccelerationSpec base;
    base.amplitude = b.number("amplitude");
    base.time_function = parse_time_function(b.get("time_function"), b.at("time_function"));
    b.finish();
    s.base_acceleration = base;
  }
  if (const json* v = o.find("initial")) {
    Obj i(*v, o.at("initial"), {"pore_pressure", "effective_stress"});
    s.initial_pore_pressure = i.number_or("pore_pressure", 0.0);
    if (!s.has_water && s.initial_pore_pressure != 0.0)
      i.at("pore_pressure")
          .fail(fmt(s.initial_pore_pressure) +
                " is not allowed in a dry scene (no \"water\" block); allowed 0");
    if (const json* stress = i.find("effective_stress"))
      s.initial_effective_stress =
          parse_initial_effective_stress(*stress, i.at("effective_stress"), s.soil.model);
    i.finish();
  }
  if (const json* v = o.find("initial_state"))
    s.geostatic = parse_initial_state(*v, o.at("initial_state"), s, o.find("initial") != nullptr);
  if (s.soil.model == SoilSpec::Model::modified_cam_clay)
    check_cam_clay_start(s, body, o.at("initial") / "effective_stress", o.at("soil"),
                         o.at("initial_state"));
  if (const json* v = o.find("boundaries"))
    s.boundaries = parse_boundaries(*v, o.at("boundaries"), body, s.has_water);
  if (const json* v = o.find("tied")) s.tied = parse_tied(*v, o.at("tied"), body);
  if (const json* v = o.find("loads")) s.loads = parse_loads(*v, o.at("loads"), body);
  s.time = parse_time(o.get("time"), o.at("time"));
  if (const json* v = o.find("lme")) s.lme = parse_lme(*v, o.at("lme"));
  if (const json* v = o.find("solver")) s.solver = parse_solver(*v, o.at("solver"));
  s.output = parse_output(o.find("output"), o.at("output"), body, s.time.end);
  o.finish();
  if (s.solver.scheme == SolverSpec::Scheme::implicit) check_implicit(s, o);
  check_prescribed_motion(s, root, o);
  check_derived(s);
  return s;
}

}  // namespace
}  // namespace scene_reader

namespace {

// The values of every "file" key (mesh and record files), resolved against the scene's folder
// as their readers resolve them.
void collect_input_files(const scene_reader::json& value, const std::string& scene_path,
                         std::vector<std::string>& out) {
  if (value.is_object()) {
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (it.key() == "file" && it.value().is_string()) {
        std::filesystem::path file(it.value().get<std::string>());
        if (file.is_relative()) file = std::filesystem::path(scene_path).parent_path() / file;
        out.push_back(file.lexically_normal().string());
      } else {
        collect_input_files(it.value(), scene_path, out);
      }
    }
  } else if (value.is_array()) {
    for (const auto& element : value) collect_input_files(element, scene_path, out);
  }
}

}  // namespace

Scene parse_scene(const std::string& text, const std::string& path,
                  const std::vector<std::string>& overrides) {
  scene_reader::json root = scene_reader::parse_json(text, path);
  for (const auto& o : overrides) scene_reader::apply_override(root, o, path);
  Scene scene = scene_reader::build_scene(root, path);
  scene.resolved_json = root.dump(-1, ' ', false, scene_reader::json::error_handler_t::replace);
  collect_input_files(root, path, scene.input_files);
  return scene;
}

Scene load_scene(const std::string& path, const std::vector<std::string>& overrides) {
  return parse_scene(read_input_file(path, kMaxSceneBytes, path), path, overrides);
}

}  // namespace otm
