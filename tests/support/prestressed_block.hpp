// A weightless saturated 1 m x 1 m block of Drucker-Prager soil with a uniform initial effective
// stress sigma' = [-100, -200, -100] kPa and p0 = 50 kPa (initial.effective_stress), on rollers
// at its bottom and left sides. With `balanced` its top and right sides carry the total traction
// sigma n that holds the stress ([0, -250] and [-150, 0] kPa); without it the right side is free.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace otm::test {

inline nlohmann::json prestressed_block(bool balanced, const std::string& integration = "point") {
  nlohmann::json j = nlohmann::json::parse(R"({
    "geometry": { "type": "rectangle", "width": 1, "height": 1, "spacing": 0.1 },
    "soil": { "model": "drucker_prager", "young_modulus": 1e7, "poisson_ratio": 0.3,
              "solid_density": 2000, "porosity": 0.4, "friction_angle": 30,
              "dilatancy_angle": 0, "cohesion": 1e4 },
    "water": { "bulk_modulus": 1e9, "permeability": 1e-9 },
    "initial": { "pore_pressure": 5e4, "effective_stress": [-1e5, -2e5, -1e5] },
    "boundaries": { "bottom": { "u_y": "fixed", "w_y": "fixed" },
                    "left": { "u_x": "fixed", "w_x": "fixed" },
                    "top": { "w_y": "fixed" }, "right": { "w_x": "fixed" } },
    "loads": [ { "boundary": "top", "traction": [0, -2.5e5] } ],
    "time": { "end": 0.02 },
    "output": { "vtu": false }
  })");
  if (balanced) j["loads"].push_back({{"boundary", "right"}, {"traction", {-1.5e5, 0}}});
  j["solver"]["integration"] = integration;
  return j;
}

}  // namespace otm::test
