// A model built from a validated scene, in its four parts: the evolving state, the fixed
// boundaries and loads, the settings, and the per-step scratch. Each phase of the explicit step
// takes the parts it touches.
#pragma once

#include "physics/loads.hpp"
#include "scene/geometry.hpp"
#include "scene/scene.hpp"
#include "solver/scratch.hpp"
#include "solver/settings.hpp"
#include "solver/state.hpp"

namespace otm {

struct Model {
  State state;
  Boundaries boundaries;
  Settings settings;
  Scratch scratch;
};

Model build_model(const Scene& scene, const Discretisation& mesh);

}  // namespace otm
