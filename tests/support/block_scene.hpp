// A free rectangular block of saturated Hencky soil built in code (no scene parser), for unit
// tests and the step benchmark; boundaries, loads and gravity are the caller's.
#pragma once

#include "scene/scene.hpp"

namespace otm::test {

inline Scene saturated_block(double width, double height, double spacing) {
  Scene s;
  s.file = "block.json";
  s.geometry.type = GeometrySpec::Type::rectangle;
  s.geometry.width = width;
  s.geometry.height = height;
  s.geometry.spacing = spacing;
  s.soil.model = SoilSpec::Model::hencky;
  s.soil.lame_lambda = 10e6;
  s.soil.shear_modulus = 4e6;
  s.soil.solid_density = 2700.0;
  s.soil.porosity = 0.3;
  s.water.bulk_modulus = 2.2e9;
  s.water.permeability = 1e-4;
  s.time.end = 1.0;
  return s;
}

}  // namespace otm::test
