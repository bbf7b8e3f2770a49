// The geometry block: a rectangle, a simple polygon (made counter-clockwise), an embankment
// (turned into a polygon) or a mesh file, each with a node spacing, sizes of at least a spacing
// and coordinates within double precision of it.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <filesystem>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include "scene/block_readers.hpp"

namespace otm::scene_reader {

namespace {

double cross(const Point& o, const Point& a, const Point& b) {
  return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
}

bool on_segment(const Point& a, const Point& b, const Point& p, double tol) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double length2 = dx * dx + dy * dy;
  double t = length2 > 0.0 ? ((p[0] - a[0]) * dx + (p[1] - a[1]) * dy) / length2 : 0.0;
  t = std::clamp(t, 0.0, 1.0);
  const double ex = a[0] + t * dx - p[0], ey = a[1] + t * dy - p[1];
  return ex * ex + ey * ey <= tol * tol;
}

bool segments_touch(const Point& a, const Point& b, const Point& c, const Point& d, double tol) {
  const double d1 = cross(c, d, a), d2 = cross(c, d, b), d3 = cross(a, b, c), d4 = cross(a, b, d);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
    return true;
  return on_segment(c, d, a, tol) || on_segment(c, d, b, tol) || on_segment(a, b, c, tol) ||
         on_segment(a, b, d, tol);
}

double extent(const std::vector<Point>& outline) {
  double xmin = outline[0][0], xmax = xmin, ymin = outline[0][1], ymax = ymin;
  for (const Point& p : outline) {
    xmin = std::min(xmin, p[0]), xmax = std::max(xmax, p[0]);
    ymin = std::min(ymin, p[1]), ymax = std::max(ymax, p[1]);
  }
  return std::max(xmax - xmin, ymax - ymin);
}

// Node spacings a scene may use [m]: far beyond, the point volumes h^2 and the LME locality
// gamma / h^2 leave the range of normal doubles.
constexpr double kMinSpacing = 1e-6, kMaxSpacing = 1e6;

double read_spacing(Obj& o) {
  const double h = o.positive("spacing");
  if (!(h >= kMinSpacing && h <= kMaxSpacing))
    o.at("spacing").fail(fmt(h) + " is out of range; allowed " + fmt6(kMinSpacing) +
                         " <= spacing <= " + fmt6(kMaxSpacing) + " (m)");
  return h;
}

// A coordinate or a size of the body, `value`, shown as `shown`.
void check_within_precision(double value, const std::string& shown, const Loc& loc,
                            double spacing) {
  if (!(std::fabs(value) <= kMaxSpacingsFromOrigin * spacing))
    loc.fail(shown + " is " + fmt6(std::fabs(value) / spacing) +
             " spacings from 0 (geometry.spacing = " + fmt(spacing) +
             "); allowed coordinates and sizes within " + fmt6(kMaxSpacingsFromOrigin) +
             " spacings (double precision)");
}

// A body spans at least one spacing across (a column one cell wide, its sides tied, is the 1D
// oedometer) and two along its longer side: a larger spacing meshes it as a single cell.
void check_spans_a_spacing(double size, const std::string& shown, const Loc& loc, double spacing,
                           const std::string& what) {
  if (!(size >= spacing))
    loc.fail(shown + " is less than one spacing (geometry.spacing = " + fmt(spacing) +
             "); allowed " + what + " >= spacing");
}

void check_longer_side(double x_extent, double y_extent, const Loc& spacing_loc, double spacing) {
  const double longer = std::max(x_extent, y_extent);
  if (!(longer >= 2.0 * spacing))
    spacing_loc.fail(fmt(spacing) + " is more than half the body's longer side, " + fmt(longer) +
                     " m; allowed spacing <= " + fmt(0.5 * longer) +
                     " (the body spans at least 2 spacings one way)");
}

std::vector<Point> parse_polygon_vertices(const json& j, const Loc& loc, double spacing,
                                          const Loc& spacing_loc) {
  if (!j.is_array()) wrong_type(j, loc, "an array of [x, y] vertices");
  std::vector<Point> v;
  for (std::size_t i = 0; i < j.size(); ++i) v.push_back(to_point(j[i], loc / i));
  const std::size_t n = v.size();
  if (n < 3) loc.fail(j, "has " + std::to_string(n) + " vertices; allowed a polygon of at least 3");
  Point low = v[0], high = low;
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t k = 0; k < 2; ++k) {
      check_within_precision(v[i][k], show(j[i]), loc / i, spacing);
      low[k] = std::min(low[k], v[i][k]);
      high[k] = std::max(high[k], v[i][k]);
    }
  }
  const double size = extent(v), tol = 1e-9 * size;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t next = (i + 1) % n;
    if (std::hypot(v[next][0] - v[i][0], v[next][1] - v[i][1]) <= tol)
      (loc / next)
          .fail(show(json(v[next])) + " repeats vertex " + std::to_string(i) +
                "; allowed distinct consecutive vertices");
  }
  // Simple polygon: adjacent edges do not fold back, other edges do not touch.
  for (std::size_t i = 0; i < n; ++i) {
    const Point &a = v[i], &b = v[(i + 1) % n], &c = v[(i + 2) % n];
    const double ab = std::hypot(b[0] - a[0], b[1] - a[1]),
                 bc = std::hypot(c[0] - b[0], c[1] - b[1]);
    const bool folds = std::fabs(cross(a, b, c)) <= 1e-12 * ab * bc &&
                       (b[0] - a[0]) * (c[0] - b[0]) + (b[1] - a[1]) * (c[1] - b[1]) < 0.0;
    if (folds)
      loc.fail(
          j, "folds back at vertex " + std::to_string((i + 1) % n) + "; allowed a simple polygon");
    for (std::size_t k = i + 2; k < n; ++k) {
      if (i == 0 && k == n - 1) continue;  // adjacent through vertex 0
      if (segments_touch(a, b, v[k], v[(k + 1) % n], tol))
        loc.fail(j, "edges " + std::to_string(i) + " and " + std::to_string(k) +
                        " cross or touch; allowed a simple polygon");
    }
  }
  double twice_area = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    twice_area += v[i][0] * v[(i + 1) % n][1] - v[(i + 1) % n][0] * v[i][1];
  if (std::fabs(twice_area) <= 1e-12 * size * size)
    loc.fail(j, "has zero area; allowed a polygon with positive area");
  for (std::size_t k = 0; k < 2; ++k)
    check_spans_a_spacing(
        high[k] - low[k],
        show(j) + " spanning " + fmt(high[k] - low[k]) + " m in " + (k == 0 ? "x" : "y"), loc,
        spacing, k == 0 ? "the polygon's width" : "the polygon's height");
  check_longer_side(high[0] - low[0], high[1] - low[1], spacing_loc, spacing);
  return v;
}

}  // namespace

bool contains(const std::vector<Point>& outline, const Point& p) {
  const double tol = 1e-9 * extent(outline);
  const std::size_t n = outline.size();
  bool inside = false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Point &a = outline[i], &b = outline[j];
    if (on_segment(a, b, p, tol)) return true;
    if ((a[1] > p[1]) != (b[1] > p[1]) &&
        p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0])
      inside = !inside;
  }
  return inside;
}

Body parse_geometry(const json& j, const Loc& loc, const std::string& scene_file, GeometrySpec& g) {
  static const EnumTable<GeometrySpec::Type> kTypes = {
      {"rectangle", GeometrySpec::Type::rectangle},
      {"polygon", GeometrySpec::Type::polygon},
      {"mesh_file", GeometrySpec::Type::mesh_file},
      {"embankment", GeometrySpec::Type::embankment}};
  g.type = peek_enum(j, loc, "type", kTypes);
  Body body;
  switch (g.type) {
    case GeometrySpec::Type::rectangle: {
      Obj o(j, loc, {"type", "width", "height", "origin", "spacing"}, "for type \"rectangle\"");
      o.get("type");
      g.width = o.positive("width");
      g.height = o.positive("height");
      if (o.find("origin")) g.origin = o.point("origin");
      g.spacing = read_spacing(o);
      o.finish();
      for (std::size_t k = 0; k < 2; ++k)
        check_within_precision(g.origin[k], show(json(g.origin)), o.at("origin"), g.spacing);
      check_within_precision(g.width, fmt(g.width), o.at("width"), g.spacing);
      check_within_precision(g.height, fmt(g.height), o.at("height"), g.spacing);
      check_spans_a_spacing(g.width, fmt(g.width), o.at("width"), g.spacing, "width");
      check_spans_a_spacing(g.height, fmt(g.height), o.at("height"), g.spacing, "height");
      check_longer_side(g.width, g.height, o.at("spacing"), g.spacing);
      const double x0 = g.origin[0], y0 = g.origin[1], x1 = x0 + g.width, y1 = y0 + g.height;
      body.known = true;
      body.outline = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
      body.boundary_names = {"left", "right", "bottom", "top"};
      body.description =
          "the rectangle [" + fmt(x0) + ", " + fmt(x1) + "] x [" + fmt(y0) + ", " + fmt(y1) + "]";
      break;
    }
    case GeometrySpec::Type::polygon: {
      Obj o(j, loc, {"type", "vertices", "edge_names", "spacing"}, "for type \"polygon\"");
      o.get("type");
      g.spacing = read_spacing(o);
      g.vertices =
          parse_polygon_vertices(o.get("vertices"), o.at("vertices"), g.spacing, o.at("spacing"));
      const std::size_t n = g.vertices.size();
      if (const json* names = o.find("edge_names")) {
        const Loc names_loc = o.at("edge_names");
        if (!names->is_array()) wrong_type(*names, names_loc, "an array of edge names");
        if (names->size() != n)
          names_loc.fail(*names, "has " + std::to_string(names->size()) + " names; allowed " +
                                     std::to_string(n) + ", one per edge");
        for (std::size_t i = 0; i < n; ++i) {
          std::string name = to_str((*names)[i], names_loc / i);
          if (!is_identifier(name))
            (names_loc / i).fail(json(name), "is not a valid name; allowed letters, digits, _");
          for (std::size_t k = 0; k < i; ++k)
            if (g.edge_names[k] == name)
              (names_loc / i)
                  .fail(json(name),
                        "repeats edge_names." + std::to_string(k) + "; allowed unique edge names");
          g.edge_names.push_back(std::move(name));
        }
      } else {
        for (std::size_t i = 0; i < n; ++i) g.edge_names.push_back("edge_" + std::to_string(i));
      }
      o.finish();
      double twice_area = 0.0;
      for (std::size_t i = 0; i < n; ++i)
        twice_area += g.vertices[i][0] * g.vertices[(i + 1) % n][1] -
                      g.vertices[(i + 1) % n][0] * g.vertices[i][1];
      if (twice_area < 0.0) {
        // Clockwise: keep vertex 0 and reverse the rest; edge i then runs along the old edge
        // n-1-i (reversed), so the edge names are reversed too and keep naming the same segment.
        std::reverse(g.vertices.begin() + 1, g.vertices.end());
        std::reverse(g.edge_names.begin(), g.edge_names.end());
      }
      body.known = true;
      body.outline = g.vertices;
      body.boundary_names = g.edge_names;
      body.description = "the polygon";
      break;
    }
    case GeometrySpec::Type::embankment: {
      Obj o(j, loc,
            {"type", "height", "crest_width", "slope", "foundation_thickness", "foundation_margin",
             "spacing"},
            "for type \"embankment\"");
      o.get("type");
      g.embankment_height = o.positive("height");
      g.crest_width = o.positive("crest_width");
      g.slope = o.positive("slope");
      g.foundation_thickness = o.positive("foundation_thickness");
      g.foundation_margin = o.positive("foundation_margin");
      g.spacing = read_spacing(o);
      o.finish();
      for (const auto& [key, size] : {std::pair<const char*, double>{"height", g.embankment_height},
                                      {"crest_width", g.crest_width},
                                      {"foundation_thickness", g.foundation_thickness},
                                      {"foundation_margin", g.foundation_margin}}) {
        check_within_precision(size, fmt(size), o.at(key), g.spacing);
        check_spans_a_spacing(size, fmt(size), o.at(key), g.spacing, key);
      }
      check_within_precision(g.slope * g.embankment_height, fmt(g.slope), o.at("slope"), g.spacing);
      // Counter-clockwise from the left end of the base; x = 0 on the axis.
      const double H = g.embankment_height, Hf = g.foundation_thickness;
      const double half_crest = 0.5 * g.crest_width, toe = half_crest + g.slope * H;
      const double half_width = toe + g.foundation_margin;
      g.vertices = {{-half_width, 0.0}, {half_width, 0.0},    {half_width, Hf},
                    {toe, Hf},          {half_crest, Hf + H}, {-half_crest, Hf + H},
                    {-toe, Hf},         {-half_width, Hf}};
      g.edge_names = {"base",  "right",      "foundation_top_right", "slope_right",
                      "crest", "slope_left", "foundation_top_left",  "left"};
      g.periodic_edges = {{"left", "right"}};
      body.known = true;
      body.outline = g.vertices;
      body.boundary_names = g.edge_names;
      body.description = "the embankment";
      break;
    }
    case GeometrySpec::Type::mesh_file: {
      Obj o(j, loc, {"type", "file", "spacing"}, "for type \"mesh_file\"");
      o.get("type");
      const std::string file = o.str("file");
      if (file.empty()) o.at("file").fail("\"\" is empty; allowed a path to a Gmsh .msh file");
      namespace fs = std::filesystem;
      fs::path resolved(file);
      if (resolved.is_relative()) resolved = fs::path(scene_file).parent_path() / resolved;
      resolved = resolved.lexically_normal();
      std::error_code ec;
      if (!fs::is_regular_file(resolved, ec))
        o.at("file").fail(json(file), "not found (looked for " + resolved.string() +
                                          "); allowed a path relative to the scene file");
      g.mesh_file = resolved.string();
      g.spacing = read_spacing(o);
      o.finish();
      break;
    }
  }
  return body;
}

}  // namespace otm::scene_reader
