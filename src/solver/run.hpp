// A whole run: discretise, build the model, loop the explicit step with the output cadence,
// the stability guard, the critical time step updates, progress and timers; write
// points.pvd, nodes.pvd, probes.csv and summary.json.
#pragma once

#include <functional>
#include <string>

#include "physics/mixture.hpp"
#include "scene/scene.hpp"
#include "solver/model.hpp"

namespace otm {

// Exit codes of `otmsoil run` (documented in README.md).
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;   // I/O or internal error
inline constexpr int kExitBadInput = 2;  // scene or command line rejected
inline constexpr int kExitUnstable = 3;  // run stopped: unstable or numerical failure

struct RunOptions {
  std::string output_dir;  // empty: output/<scene name>
  int threads = 0;         // 0: OpenMP default
  bool progress = true;    // progress line / log lines on stderr
  // Called after the initial state and after every step (tests and validation sample here).
  std::function<void(const Model&)> observer;
};

struct RunResult {
  int exit_code = kExitOk;
  std::string status;  // "completed", "unstable", "lme_failure"
  std::string message;
  long steps = 0;
  double time = 0.0;
  std::string output_dir;
};

// Discretises the scene and builds the model; throws SceneError for problems found only after
// meshing (probes outside a meshed body). Does not touch the output directory.
Model prepare_model(const Scene& scene, Discretisation* mesh_out = nullptr);

// Runs a validated scene. Writes outputs under the output directory.
RunResult run_scene(const Scene& scene, const RunOptions& options);

// The "Dynamic regime" block of `otmsoil check` for a saturated scene: omega and H (with their
// definitions), Pi1, Pi2 and the Zienkiewicz zone with its thresholds.
std::string dynamic_regime_report(const Scene& scene, const Derived& d, double drainage_length);

// The text of `otmsoil check`: derived quantities, time step estimates, sizes.
std::string check_report(const Scene& scene);

}  // namespace otm
