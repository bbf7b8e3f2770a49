// A saturated rectangle of the seed's embankment soil (§5), elastic (Hencky): rho = 2116.7
// kg/m^3, G = 19.23 MPa, V_s = 95.3 m/s, V_p = 215.6 m/s undrained; for the wave and tied-side
// tests of both schemes.
#pragma once

#include <nlohmann/json.hpp>

namespace otm::test {

inline nlohmann::json embankment_soil_layer(double width, double height, double spacing) {
  return {{"geometry",
           {{"type", "rectangle"}, {"width", width}, {"height", height}, {"spacing", spacing}}},
          {"soil",
           {{"model", "hencky"},
            {"young_modulus", 50e6},
            {"poisson_ratio", 0.3},
            {"solid_density", 2647},
            {"porosity", 0.322}}},
          {"water", {{"bulk_modulus", 1e7}, {"density", 1000}, {"permeability", 1e-5}}},
          {"time", {{"end", 1.0}, {"cfl", 0.8}}},
          {"output", {{"vtu", false}}}};
}

}  // namespace otm::test
