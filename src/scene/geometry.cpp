#include "scene/geometry.hpp"

#include <gmsh.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <sstream>
#include <unordered_map>
#include <utility>

#include "scene/msh_check.hpp"

namespace otm {
namespace {

// Twice the signed area of (a, b, c): positive when counter-clockwise.
double twice_signed_area(double ax, double ay, double bx, double by, double cx, double cy) {
  return (bx - ax) * (cy - ay) - (by - ay) * (cx - ax);
}

double twice_signed_area(const Discretisation& d, const std::array<int, 3>& t) {
  return twice_signed_area(d.node_x[t[0]], d.node_y[t[0]], d.node_x[t[1]], d.node_y[t[1]],
                           d.node_x[t[2]], d.node_y[t[2]]);
}

std::string number(double value, int digits = 10) {
  std::ostringstream out;
  out.precision(digits);
  out << value;
  return out.str();
}

[[noreturn]] void fail(const std::string& scene_file, const std::string& key,
                       const std::string& message) {
  throw SceneError(scene_file + ": " + key + ": " + message);
}

void require_spacing(const GeometrySpec& g, const std::string& scene_file) {
  if (!(g.spacing > 0.0) || !std::isfinite(g.spacing))
    fail(scene_file, "geometry.spacing", number(g.spacing) + " must be a finite number > 0");
}

// One material point per triangle, at its barycentre, with its area as volume.
void add_points(Discretisation& d) {
  const std::size_t n = d.triangles.size();
  d.point_x.resize(n);
  d.point_y.resize(n);
  d.point_volume.resize(n);
  for (std::size_t e = 0; e < n; ++e) {
    const auto& t = d.triangles[e];
    d.point_x[e] = (d.node_x[t[0]] + d.node_x[t[1]] + d.node_x[t[2]]) / 3.0;
    d.point_y[e] = (d.node_y[t[0]] + d.node_y[t[1]] + d.node_y[t[2]]) / 3.0;
    d.point_volume[e] = 0.5 * twice_signed_area(d, t);
  }
}

void finish_boundary_nodes(BoundaryMesh& b) {
  std::sort(b.nodes.begin(), b.nodes.end());
  b.nodes.erase(std::unique(b.nodes.begin(), b.nodes.end()), b.nodes.end());
}

Discretisation discretise_rectangle(const GeometrySpec& g, const std::string& scene_file) {
  require_spacing(g, scene_file);
  if (!(g.width > 0.0) || !std::isfinite(g.width))
    fail(scene_file, "geometry.width", number(g.width) + " must be a finite number > 0");
  if (!(g.height > 0.0) || !std::isfinite(g.height))
    fail(scene_file, "geometry.height", number(g.height) + " must be a finite number > 0");
  const double cells_x = std::max(1.0, std::round(g.width / g.spacing));
  const double cells_y = std::max(1.0, std::round(g.height / g.spacing));
  if ((cells_x + 1.0) * (cells_y + 1.0) > 1e8)
    fail(scene_file, "geometry.spacing",
         number(g.spacing) + " gives " + number(cells_x) + " x " + number(cells_y) +
             " cells; at most 1e8 nodes are allowed");
  const int nx = static_cast<int>(cells_x);
  const int ny = static_cast<int>(cells_y);
  const double x0 = g.origin[0], y0 = g.origin[1];

  Discretisation d;
  d.spacing = g.spacing;
  const std::size_t node_count =
      static_cast<std::size_t>(nx + 1) * static_cast<std::size_t>(ny + 1);
  d.node_x.reserve(node_count);
  d.node_y.reserve(node_count);
  // The last row and column are set exactly, so the far sides lie at origin + size.
  for (int j = 0; j <= ny; ++j) {
    const double y = j == ny ? y0 + g.height : y0 + g.height * j / ny;
    for (int i = 0; i <= nx; ++i) {
      d.node_x.push_back(i == nx ? x0 + g.width : x0 + g.width * i / nx);
      d.node_y.push_back(y);
    }
  }
  const auto id = [nx](int i, int j) { return j * (nx + 1) + i; };

  d.triangles.reserve(2 * static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny));
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      const int n00 = id(i, j), n10 = id(i + 1, j), n01 = id(i, j + 1), n11 = id(i + 1, j + 1);
      if ((i + j) % 2 == 0) {  // diagonal bottom-left to top-right
        d.triangles.push_back({n00, n10, n11});
        d.triangles.push_back({n00, n11, n01});
      } else {  // diagonal bottom-right to top-left
        d.triangles.push_back({n00, n10, n01});
        d.triangles.push_back({n10, n11, n01});
      }
    }
  }
  add_points(d);

  // Segments are listed in the order met walking counter-clockwise around the body.
  BoundaryMesh& bottom = d.boundaries["bottom"];
  for (int i = 0; i < nx; ++i) bottom.segments.push_back({id(i, 0), id(i + 1, 0)});
  BoundaryMesh& right = d.boundaries["right"];
  for (int j = 0; j < ny; ++j) right.segments.push_back({id(nx, j), id(nx, j + 1)});
  BoundaryMesh& top = d.boundaries["top"];
  for (int i = nx; i > 0; --i) top.segments.push_back({id(i, ny), id(i - 1, ny)});
  BoundaryMesh& left = d.boundaries["left"];
  for (int j = ny; j > 0; --j) left.segments.push_back({id(0, j), id(0, j - 1)});
  for (auto& [name, boundary] : d.boundaries) {
    for (const auto& s : boundary.segments) {
      boundary.nodes.push_back(s[0]);
      boundary.nodes.push_back(s[1]);
    }
    finish_boundary_nodes(boundary);
  }
  return d;
}

// ---------------------------------------------------------------------------------------
// Gmsh (polygons and .msh files)

// Gmsh keeps global state and is not thread-safe; one session at a time.
std::mutex& gmsh_mutex() {
  static std::mutex mutex;
  return mutex;
}

// Gmsh sets the process-wide OpenMP thread count from General.NumThreads: the session
// restores the caller's count when it ends.
class GmshSession {
 public:
  GmshSession() : omp_threads_(omp_get_max_threads()) {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.NumThreads", 1);
  }
  ~GmshSession() {
    try {
      gmsh::finalize();
    } catch (...) {  // nothing useful to do while unwinding
    }
    omp_set_num_threads(omp_threads_);
  }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;

 private:
  int omp_threads_;
};

// Runs `body` in a Gmsh session; Gmsh errors (thrown as std::string in Gmsh 4.8, as
// std::exception in later versions) become SceneError "<scene_file>: <key>: ...".
template <class Body>
Discretisation with_gmsh(const std::string& scene_file, const std::string& key, Body body) {
  const std::lock_guard<std::mutex> lock(gmsh_mutex());
  try {
    GmshSession session;
    return body();
  } catch (const SceneError&) {
    throw;
  } catch (const std::string& message) {
    fail(scene_file, key, "Gmsh: " + message);
  } catch (const std::exception& e) {
    fail(scene_file, key, std::string("Gmsh: ") + e.what());
  } catch (...) {
    fail(scene_file, key, "Gmsh: unknown error");
  }
}

std::uint64_t edge_key(int a, int b) {
  const auto lo = static_cast<std::uint64_t>(std::min(a, b));
  const auto hi = static_cast<std::uint64_t>(std::max(a, b));
  return (hi << 32) | lo;
}

// Morton (Z-order) key of a position on a grid of cell size h from (x0, y0).
std::uint64_t morton_key(double x, double y, double x0, double y0, double h) {
  auto spread = [](std::uint64_t v) {  // 21 bits -> every other bit
    v &= 0x1FFFFF;
    v = (v | v << 32) & 0x1F00000000FFFFull;
    v = (v | v << 16) & 0x1F0000FF0000FFull;
    v = (v | v << 8) & 0x100F00F00F00F00Full;
    v = (v | v << 4) & 0x10C30C30C30C30C3ull;
    v = (v | v << 2) & 0x1249249249249249ull;
    return v;
  };
  const auto cell = [h](double v) { return static_cast<std::uint64_t>(std::max(0.0, v / h)); };
  return spread(cell(x - x0)) | spread(cell(y - y0)) << 1;
}

// Order of `count` items by the Morton key of their positions (ties by index).
std::vector<int> spatial_order(const std::vector<double>& x, const std::vector<double>& y,
                               double x0, double y0, double h) {
  std::vector<std::uint64_t> key(x.size());
  for (std::size_t i = 0; i < x.size(); ++i) key[i] = morton_key(x[i], y[i], x0, y0, h);
  std::vector<int> order(x.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return key[a] < key[b]; });
  return order;
}

// Renumbers the nodes and the triangles (and their points) of an unstructured mesh along a
// Z-order curve. Gmsh numbers them in no spatial order; this way a thread's block of nodes
// gathers mostly from its own block of points, which keeps the OpenMP phases in cache.
void sort_spatially(Discretisation& d) {
  if (d.node_x.empty()) return;
  const double x0 = *std::min_element(d.node_x.begin(), d.node_x.end());
  const double y0 = *std::min_element(d.node_y.begin(), d.node_y.end());
  const std::vector<int> node_order = spatial_order(d.node_x, d.node_y, x0, y0, d.spacing);
  std::vector<int> new_id(node_order.size());
  std::vector<double> nx(node_order.size()), ny(node_order.size());
  for (std::size_t k = 0; k < node_order.size(); ++k) {
    new_id[node_order[k]] = static_cast<int>(k);
    nx[k] = d.node_x[node_order[k]];
    ny[k] = d.node_y[node_order[k]];
  }
  d.node_x = std::move(nx);
  d.node_y = std::move(ny);
  for (auto& t : d.triangles) {
    for (int& a : t) a = new_id[a];
  }
  for (auto& [name, boundary] : d.boundaries) {
    for (int& a : boundary.nodes) a = new_id[a];
    for (auto& segment : boundary.segments) {
      for (int& a : segment) a = new_id[a];
    }
    finish_boundary_nodes(boundary);
  }
  const std::vector<int> point_order = spatial_order(d.point_x, d.point_y, x0, y0, d.spacing);
  std::vector<std::array<int, 3>> triangles(point_order.size());
  for (std::size_t k = 0; k < point_order.size(); ++k) triangles[k] = d.triangles[point_order[k]];
  d.triangles = std::move(triangles);
  add_points(d);
}

// Converts the 2D mesh of the current Gmsh model: the nodes used by triangles and the
// triangles, made counter-clockwise, both numbered along a Z-order curve (sort_spatially);
// one boundary per named 1D physical group (unnamed groups become "physical_<tag>"), segments
// oriented with the body on their left.
Discretisation read_gmsh_model(double spacing, const std::string& scene_file,
                               const std::string& key) {
  std::vector<int> types_2d;
  gmsh::model::mesh::getElementTypes(types_2d, 2);
  for (const int type : types_2d) {
    if (type != 2) {
      std::string name;
      int dim = 0, order = 0, nodes = 0, primary = 0;
      std::vector<double> local;
      gmsh::model::mesh::getElementProperties(type, name, dim, order, nodes, local, primary);
      fail(scene_file, key,
           "the mesh has 2D elements of type '" + name +
               "'; only linear triangles (Gmsh element type 2) are supported");
    }
  }
  std::vector<std::size_t> triangle_tags, triangle_nodes;
  gmsh::model::mesh::getElementsByType(2, triangle_tags, triangle_nodes);
  if (triangle_tags.empty())
    fail(scene_file, key,
         "the mesh has no triangles (a .msh file with physical groups must include a physical "
         "surface, or be saved with Mesh.SaveAll = 1)");

  std::vector<std::size_t> used_tags = triangle_nodes;
  std::sort(used_tags.begin(), used_tags.end());
  used_tags.erase(std::unique(used_tags.begin(), used_tags.end()), used_tags.end());
  std::unordered_map<std::size_t, int> index_of_tag;
  index_of_tag.reserve(used_tags.size());
  for (std::size_t i = 0; i < used_tags.size(); ++i)
    index_of_tag.emplace(used_tags[i], static_cast<int>(i));

  Discretisation d;
  d.spacing = spacing;
  d.node_x.assign(used_tags.size(), 0.0);
  d.node_y.assign(used_tags.size(), 0.0);
  {
    std::vector<std::size_t> node_tags;
    std::vector<double> coordinates, parametric;
    gmsh::model::mesh::getNodes(node_tags, coordinates, parametric, -1, -1, false, false);
    for (std::size_t k = 0; k < node_tags.size(); ++k) {
      const auto found = index_of_tag.find(node_tags[k]);
      if (found == index_of_tag.end()) continue;
      for (std::size_t c = 0; c < 3; ++c) {
        const double v = coordinates[3 * k + c];
        if (!std::isfinite(v) || std::abs(v) > kMaxSpacingsFromOrigin * spacing)
          fail(scene_file, key,
               "node " + std::to_string(node_tags[k]) + " has " + "xyz"[c] + " = " + number(v) +
                   "; allowed finite coordinates within " + number(kMaxSpacingsFromOrigin, 6) +
                   " spacings (geometry.spacing = " + number(spacing) + ") of 0");
      }
      if (std::abs(coordinates[3 * k + 2]) > 1e-9 * spacing)
        fail(scene_file, key,
             "node " + std::to_string(node_tags[k]) + " has z = " + number(coordinates[3 * k + 2]) +
                 "; the mesh must lie in the plane z = 0");
      d.node_x[found->second] = coordinates[3 * k];
      d.node_y[found->second] = coordinates[3 * k + 1];
    }
  }

  const double min_twice_area = 1e-12 * spacing * spacing;
  d.triangles.resize(triangle_tags.size());
  std::unordered_map<std::uint64_t, int> owner_of_edge;
  owner_of_edge.reserve(3 * triangle_tags.size());
  for (std::size_t e = 0; e < triangle_tags.size(); ++e) {
    auto& t = d.triangles[e];
    for (std::size_t k = 0; k < 3; ++k) t[k] = index_of_tag.at(triangle_nodes[3 * e + k]);
    const double twice_area = twice_signed_area(d, t);
    if (std::abs(twice_area) <= min_twice_area)
      fail(scene_file, key,
           "triangle " + std::to_string(triangle_tags[e]) + " is degenerate (area " +
               number(0.5 * twice_area) + ")");
    if (twice_area < 0.0) std::swap(t[1], t[2]);
    for (std::size_t k = 0; k < 3; ++k)
      owner_of_edge.emplace(edge_key(t[k], t[(k + 1) % 3]), static_cast<int>(e));
  }
  add_points(d);

  gmsh::vectorpair groups;
  gmsh::model::getPhysicalGroups(groups, 1);
  for (const auto& [dim, group_tag] : groups) {
    std::string name;
    gmsh::model::getPhysicalName(dim, group_tag, name);
    if (name.empty()) name = "physical_" + std::to_string(group_tag);
    BoundaryMesh& boundary = d.boundaries[name];
    std::vector<int> curves;
    gmsh::model::getEntitiesForPhysicalGroup(dim, group_tag, curves);
    for (const int curve : curves) {
      std::vector<std::size_t> line_tags, line_nodes;
      gmsh::model::mesh::getElementsByType(1, line_tags, line_nodes, curve);
      for (std::size_t s = 0; s < line_tags.size(); ++s) {
        const auto a = index_of_tag.find(line_nodes[2 * s]);
        const auto b = index_of_tag.find(line_nodes[2 * s + 1]);
        const auto owner = a == index_of_tag.end() || b == index_of_tag.end()
                               ? owner_of_edge.end()
                               : owner_of_edge.find(edge_key(a->second, b->second));
        if (owner == owner_of_edge.end())
          fail(scene_file, key,
               "boundary '" + name + "': line element " + std::to_string(line_tags[s]) +
                   " is not an edge of a triangle");
        std::array<int, 2> segment{a->second, b->second};
        const auto& t = d.triangles[owner->second];
        const int third = t[0] != segment[0] && t[0] != segment[1]   ? t[0]
                          : t[1] != segment[0] && t[1] != segment[1] ? t[1]
                                                                     : t[2];
        if (twice_signed_area(d.node_x[segment[0]], d.node_y[segment[0]], d.node_x[segment[1]],
                              d.node_y[segment[1]], d.node_x[third], d.node_y[third]) < 0.0)
          std::swap(segment[0], segment[1]);
        boundary.segments.push_back(segment);
        boundary.nodes.push_back(segment[0]);
        boundary.nodes.push_back(segment[1]);
      }
    }
    finish_boundary_nodes(boundary);
  }
  sort_spatially(d);
  return d;
}

Discretisation discretise_polygon(const GeometrySpec& g, const std::string& scene_file) {
  require_spacing(g, scene_file);
  const auto& v = g.vertices;
  const std::size_t n = v.size();
  if (n < 3)
    fail(scene_file, "geometry.vertices",
         std::to_string(n) + " vertices; a polygon needs at least 3");
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i][0]) || !std::isfinite(v[i][1]))
      fail(scene_file, "geometry.vertices", "vertex " + std::to_string(i) + " is not finite");
    const auto& q = v[(i + 1) % n];
    const double length = std::hypot(q[0] - v[i][0], q[1] - v[i][1]);
    if (!(length > 1e-9 * g.spacing))
      fail(scene_file, "geometry.vertices",
           "vertices " + std::to_string(i) + " and " + std::to_string((i + 1) % n) + " are " +
               number(length) + " m apart, less than 1e-9 x geometry.spacing = " +
               number(g.spacing) + "; allowed edges longer than 1e-9 spacings");
  }
  const double twice_area = polygon_twice_area(v);
  if (!(twice_area > 0.0))
    fail(scene_file, "geometry.vertices",
         "signed area " + number(0.5 * twice_area) +
             "; the vertices must be listed counter-clockwise");
  if (0.5 * twice_area / (g.spacing * g.spacing) > 1e8)
    fail(scene_file, "geometry.spacing",
         number(g.spacing) + " gives about " + number(0.5 * twice_area / (g.spacing * g.spacing)) +
             " nodes; at most 1e8 nodes are allowed");
  if (!g.edge_names.empty() && g.edge_names.size() != n)
    fail(scene_file, "geometry.edge_names",
         std::to_string(g.edge_names.size()) + " names for " + std::to_string(n) +
             " edges; give one name per edge (vertex i to i+1) or none");
  std::vector<std::string> names(n);
  for (std::size_t i = 0; i < n; ++i) {
    names[i] = g.edge_names.empty() ? "edge_" + std::to_string(i) : g.edge_names[i];
    if (names[i].empty())
      fail(scene_file, "geometry.edge_names",
           "edge " + std::to_string(i) + " has an empty name; names must be non-empty");
  }

  Discretisation d = with_gmsh(scene_file, "geometry", [&] {
    gmsh::model::add("polygon");
    std::vector<int> points(n), lines(n);
    for (std::size_t i = 0; i < n; ++i)
      points[i] = gmsh::model::geo::addPoint(v[i][0], v[i][1], 0.0, g.spacing);
    for (std::size_t i = 0; i < n; ++i)
      lines[i] = gmsh::model::geo::addLine(points[i], points[(i + 1) % n]);
    const int loop = gmsh::model::geo::addCurveLoop(lines);
    gmsh::model::geo::addPlaneSurface({loop});
    gmsh::model::geo::synchronize();
    // Edges sharing a name form one boundary (one physical group).
    std::vector<std::pair<std::string, std::vector<int>>> groups;
    for (std::size_t i = 0; i < n; ++i) {
      auto group = std::find_if(groups.begin(), groups.end(),
                                [&](const auto& entry) { return entry.first == names[i]; });
      if (group == groups.end()) group = groups.emplace(groups.end(), names[i], std::vector<int>{});
      group->second.push_back(lines[i]);
    }
    for (const auto& [name, curves] : groups)
      gmsh::model::setPhysicalName(1, gmsh::model::addPhysicalGroup(1, curves), name);
    // Periodic pairs: the second edge is meshed as the translate of the first, so the two
    // carry nodes at matching positions (needed by the scene's "tied" boundaries).
    for (const auto& [first, second] : g.periodic_edges) {
      const auto edge_of = [&](const std::string& name) {
        const auto found = std::find(names.begin(), names.end(), name);
        if (found == names.end())
          fail(scene_file, "geometry", "periodic edge '" + name + "' is not an edge name");
        return static_cast<std::size_t>(found - names.begin());
      };
      const std::size_t i = edge_of(first), k = edge_of(second);
      const auto& a0 = v[i];
      const auto& a1 = v[(i + 1) % n];
      const auto& b0 = v[k];
      const auto& b1 = v[(k + 1) % n];
      // Edges of a counter-clockwise outline facing each other run in opposite directions.
      const double tx = b1[0] - a0[0], ty = b1[1] - a0[1];
      if (std::hypot(b0[0] - a1[0] - tx, b0[1] - a1[1] - ty) > 1e-9 * g.spacing)
        fail(scene_file, "geometry",
             "periodic edges '" + first + "' and '" + second + "' are not translates");
      gmsh::model::mesh::setPeriodic(1, {lines[k]}, {lines[i]},
                                     {1, 0, 0, tx, 0, 1, 0, ty, 0, 0, 1, 0, 0, 0, 0, 1});
    }
    gmsh::option::setNumber("Mesh.Algorithm", 6);  // Frontal-Delaunay
    gmsh::option::setNumber("Mesh.MeshSizeMax", g.spacing);
    // Meshing errors are raised inside an OpenMP region, where an exception would
    // terminate the program: let Gmsh log them instead, and report the last one.
    gmsh::option::setNumber("General.AbortOnError", 0);
    gmsh::model::mesh::generate(2);
    std::string error;
    gmsh::logger::getLastError(error);
    gmsh::option::setNumber("General.AbortOnError", 2);
    if (!error.empty())
      fail(scene_file, "geometry.vertices", "Gmsh cannot mesh the polygon: " + error);
    return read_gmsh_model(g.spacing, scene_file, "geometry");
  });

  // A self-intersecting outline meshes into something other than the polygon.
  double meshed_volume = 0.0;
  for (const double volume : d.point_volume) meshed_volume += volume;
  if (std::abs(meshed_volume - 0.5 * twice_area) > 1e-8 * 0.5 * twice_area)
    fail(scene_file, "geometry.vertices",
         "the meshed area " + number(meshed_volume) + " differs from the polygon area " +
             number(0.5 * twice_area) + "; the outline must not intersect itself");
  return d;
}

Discretisation discretise_mesh_file(const GeometrySpec& g, const std::string& scene_file) {
  require_spacing(g, scene_file);
  if (g.mesh_file.empty()) fail(scene_file, "geometry.file", "is empty; give a Gmsh .msh file");
  namespace fs = std::filesystem;
  fs::path path(g.mesh_file);
  // A relative path that does not exist from the working directory is taken relative to
  // the scene file's directory.
  std::error_code ignored;
  if (path.is_relative() && !fs::exists(path, ignored) && !scene_file.empty()) {
    const fs::path beside_scene = fs::path(scene_file).parent_path() / path;
    if (fs::exists(beside_scene, ignored)) path = beside_scene;
  }
  std::ifstream in(path);
  if (!fs::is_regular_file(path, ignored) || !in.good())
    fail(scene_file, "geometry.file", g.mesh_file + " cannot be read (no such readable file)");
  // Gmsh would run anything else through its .geo script parser.
  std::string first_line;
  std::getline(in, first_line);
  if (first_line.rfind("$MeshFormat", 0) != 0)
    fail(scene_file, "geometry.file",
         g.mesh_file + " is not a Gmsh .msh file (it must start with $MeshFormat)");
  in.seekg(0);
  check_msh(in, scene_file + ": geometry.file: " + g.mesh_file);
  in.close();
  return with_gmsh(scene_file, "geometry.file", [&] {
    gmsh::open(path.string());
    return read_gmsh_model(g.spacing, scene_file, "geometry.file");
  });
}

}  // namespace

Discretisation discretise(const GeometrySpec& geometry, const std::string& scene_file) {
  switch (geometry.type) {
    case GeometrySpec::Type::rectangle:
      return discretise_rectangle(geometry, scene_file);
    case GeometrySpec::Type::polygon:
    case GeometrySpec::Type::embankment:  // vertices and edge names set by the scene parser
      return discretise_polygon(geometry, scene_file);
    case GeometrySpec::Type::mesh_file:
      return discretise_mesh_file(geometry, scene_file);
  }
  fail(scene_file, "geometry.type", "unknown geometry type");
}

double polygon_twice_area(const std::vector<std::array<double, 2>>& v) {
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const auto& p = v[i];
    const auto& q = v[(i + 1) % v.size()];
    sum += p[0] * q[1] - q[0] * p[1];
  }
  return sum;
}

bool contains(const Discretisation& d, double x, double y) {
  const double tolerance = 1e-9 * d.spacing;
  for (const auto& t : d.triangles) {
    const double ax = d.node_x[t[0]], ay = d.node_y[t[0]];
    const double bx = d.node_x[t[1]], by = d.node_y[t[1]];
    const double cx = d.node_x[t[2]], cy = d.node_y[t[2]];
    if (x < std::min({ax, bx, cx}) - tolerance || x > std::max({ax, bx, cx}) + tolerance ||
        y < std::min({ay, by, cy}) - tolerance || y > std::max({ay, by, cy}) + tolerance)
      continue;
    // Signed distance of (x, y) to each edge line, positive inside (counter-clockwise).
    const auto inside_of = [&](double px, double py, double qx, double qy) {
      const double length = std::hypot(qx - px, qy - py);
      return twice_signed_area(px, py, qx, qy, x, y) >= -tolerance * length;
    };
    if (inside_of(ax, ay, bx, by) && inside_of(bx, by, cx, cy) && inside_of(cx, cy, ax, ay))
      return true;
  }
  return false;
}

}  // namespace otm
