// The small valid scene that scene tests change one thing in: a 1 m x 2 m saturated Hencky
// column at h = 0.1 m, its base fixed vertically, a traction on its top.
#pragma once

#include <nlohmann/json.hpp>

namespace otm::test {

inline nlohmann::json column_scene() {
  return nlohmann::json::parse(R"({
    "geometry": { "type": "rectangle", "width": 1, "height": 2, "spacing": 0.1 },
    "soil": { "model": "hencky", "young_modulus": 1e7, "poisson_ratio": 0.3,
              "solid_density": 2700, "porosity": 0.4 },
    "water": { "bulk_modulus": 2e9, "permeability": 1e-4 },
    "time": { "end": 1.0 },
    "boundaries": { "bottom": { "u_y": "fixed" } },
    "loads": [ { "boundary": "top", "traction": [0, -1e4] } ]
  })");
}

}  // namespace otm::test
