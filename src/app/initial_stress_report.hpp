// The "Initial stress" block of `otmsoil check` for a scene with initial.effective_stress: the
// total stress, the largest out-of-balance nodal force at t = 0, and each boundary with a free
// component whose loads do not apply the traction sigma n that holds the stress.
#pragma once

#include <string>

#include "scene/geometry.hpp"
#include "scene/scene.hpp"
#include "step/model.hpp"

namespace otm {

// `m` after initialise(); its nodes are restored after the forces are taken.
std::string initial_stress_report(const Scene& scene, Model& m, const Discretisation& mesh);

}  // namespace otm
