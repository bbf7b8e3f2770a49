// Geometry -> nodes, material points and named boundaries (OTM initial discretisation):
// nodes of a triangulation at the nominal spacing (structured for rectangles, Gmsh for
// polygons and .msh files), one material point at each triangle's barycentre with the
// triangle's area (x 1 m thickness) as initial volume.
#pragma once

#include <array>
#include <map>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace otm {

struct BoundaryMesh {
  std::vector<int> nodes;  // ascending, unique
  std::vector<std::array<int, 2>>
      segments;  // node pairs, body on the left (outward normal (dy,-dx))
};

struct Discretisation {
  std::vector<double> node_x, node_y;
  std::vector<double> point_x, point_y, point_volume;
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise node ids
  std::map<std::string, BoundaryMesh> boundaries;
  double spacing = 0.0;  // nominal node spacing h [m]
};

// Throws SceneError (naming the scene file and geometry key) if the geometry cannot be meshed.
Discretisation discretise(const GeometrySpec& geometry, const std::string& scene_file);

// Twice the signed area of a polygon (positive when counter-clockwise).
double polygon_twice_area(const std::vector<std::array<double, 2>>& vertices);

// True if (x, y) lies inside or on the boundary of the triangulated body.
bool contains(const Discretisation& d, double x, double y);

}  // namespace otm
