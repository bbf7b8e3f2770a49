// Dimensionless time functions that scale loads, prescribed velocities and base shaking.
#pragma once

namespace otm {

struct TimeFunction {
  enum class Type { constant, ramp, half_cosine, harmonic };
  Type type = Type::constant;
  double duration = 0.0;   // ramp, half_cosine: rise time t_r [s] (value 1 after it)
  double frequency = 0.0;  // harmonic: f [Hz]; value sin(2 pi f t + phase)
  double phase = 0.0;      // harmonic: [rad]
  double ramp_periods =
      0.0;  // harmonic: half-cosine envelope over this many periods (smooth start)

  double operator()(double t) const;
};

}  // namespace otm
