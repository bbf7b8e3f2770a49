// A saturated rectangle of the seed's embankment soil (§5), elastic (Hencky): rho = 2116.7
// kg/m^3, G = 19.23 MPa, V_s = 95.3 m/s, V_p = 215.6 m/s undrained; for the wave and tied-side
// tests of both schemes.
#pragma once

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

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

// DIR/pulse.txt: the record of a sin^2 traction pulse of 0.05 s (101 samples), for a load's
// time function {"type": "record", "file": "pulse.txt"}.
inline void write_pulse_record(const std::string& dir) {
  std::ofstream pulse(dir + "/pulse.txt");
  pulse.precision(17);
  pulse << "# time [s], traction factor: sin^2 pulse of 0.05 s\n";
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.05 * i / 100.0;
    pulse << t << ", " << std::pow(std::sin(M_PI * t / 0.05), 2) << "\n";
  }
}

// The P pulse column of the absorbing-boundary tests: a 1 m x 40 m layer at h = 0.5 m between
// smooth walls, the pulse record written to DIR as a total traction of 100 kPa on the top, to
// 0.3 s at cfl 0.4 (explicit dashpots, at the predicted velocity, need 2 V_p dt / h below about
// 1); the base absorbing, or fixed.
inline nlohmann::json pulse_column_scene(const std::string& dir, bool absorbing) {
  write_pulse_record(dir);
  nlohmann::json j = embankment_soil_layer(1.0, 40.0, 0.5);
  j["boundaries"] = {{"left", {{"u_x", "fixed"}, {"w_x", "fixed"}}},
                     {"right", {{"u_x", "fixed"}, {"w_x", "fixed"}}}};
  if (absorbing)
    j["boundaries"]["bottom"] = {{"absorbing", true}, {"w_y", "fixed"}};
  else
    j["boundaries"]["bottom"] = {{"u_y", "fixed"}, {"w_y", "fixed"}};
  j["loads"] =
      nlohmann::json::array({{{"boundary", "top"},
                              {"traction", {0, -1e5}},
                              {"time_function", {{"type", "record"}, {"file", "pulse.txt"}}}}});
  j["time"]["end"] = 0.3;
  j["time"]["cfl"] = 0.4;
  return j;
}

}  // namespace otm::test
