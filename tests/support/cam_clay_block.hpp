// A weightless saturated 1 m x 1 m block of Modified Cam-Clay (the §7.3 example soil:
// lambda* = 0.1, kappa* = 0.02, M = 1, G = 3 MPa) at a uniform isotropic p'_0 = 100 kPa with
// p'_c0 = R0 p'_0 and p0 = 0 (initial.effective_stress), impervious (w fixed on every side),
// K_w = 1e10 Pa, on rollers at its bottom and left sides. Its right side carries the total
// traction [-p'_0, 0] that holds the start; its top is moved down at `velocity` (m/s) after a
// half-cosine start over 0.05 s, so that to time.end = `duration` it settles by
// velocity (duration - 0.025) m. Consistent integration: a balanced uniform stress leaves no
// nodal residuals at the corners.
#pragma once

#include <cmath>
#include <cstddef>
#include <nlohmann/json.hpp>

#include "core/fields.hpp"

namespace otm::test {

struct PointStress {
  double pressure, q;  // p' and q of the Kirchhoff stress tau' = J sigma' [Pa]
};

inline PointStress point_stress(const Points& p, std::size_t i) {
  const double J = p.J[i];
  const double t[3] = {J * p.sxx[i], J * p.syy[i], J * p.szz[i]}, txy = J * p.sxy[i];
  const double mean = (t[0] + t[1] + t[2]) / 3.0;
  double squares = 2.0 * txy * txy;
  for (const double v : t) squares += (v - mean) * (v - mean);
  return {-mean, std::sqrt(1.5 * squares)};
}

inline nlohmann::json cam_clay_block(double ratio, double velocity, double duration,
                                     double spacing = 0.2) {
  nlohmann::json j = nlohmann::json::parse(R"({
    "geometry": { "type": "rectangle", "width": 1, "height": 1 },
    "soil": { "model": "modified_cam_clay", "lambda_star": 0.1, "kappa_star": 0.02,
              "critical_state_ratio": 1.0, "shear_modulus": 3e6,
              "solid_density": 2000, "porosity": 0.4 },
    "water": { "bulk_modulus": 1e10, "permeability": 1e-9 },
    "initial": { "effective_stress": [-1e5, -1e5, -1e5] },
    "boundaries": { "bottom": { "u_y": "fixed", "w_x": "fixed", "w_y": "fixed" },
                    "left": { "u_x": "fixed", "w_x": "fixed", "w_y": "fixed" },
                    "right": { "w_x": "fixed", "w_y": "fixed" } },
    "loads": [ { "boundary": "right", "traction": [-1e5, 0] } ],
    "solver": { "integration": "consistent" },
    "output": { "vtu": false }
  })");
  j["geometry"]["spacing"] = spacing;
  j["soil"]["preconsolidation_pressure"] = ratio * 1e5;
  j["boundaries"]["top"] = {
      {"u_y",
       {{"velocity", -velocity}, {"time_function", {{"type", "half_cosine"}, {"duration", 0.05}}}}},
      {"w_x", "fixed"},
      {"w_y", "fixed"}};
  j["time"] = {{"end", duration}};
  return j;
}

}  // namespace otm::test
