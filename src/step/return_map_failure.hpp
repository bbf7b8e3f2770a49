// A material point whose return map did not converge (Modified Cam-Clay), thrown by the
// effective-stress phase after its loop. It is an Unstable (exit 3); the time loop adds the
// step, time and dt to the message, as for any other unstable stop.
#pragma once

#include <cstddef>
#include <string>

#include "step/unstable.hpp"

namespace otm {

class ReturnMapFailure : public Unstable {
 public:
  ReturnMapFailure(std::size_t point_index, const std::string& message)
      : Unstable(message), point(point_index) {}
  std::size_t point;
};

}  // namespace otm
