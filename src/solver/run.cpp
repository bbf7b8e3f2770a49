#include "solver/run.hpp"

#include <omp.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "core/format.hpp"
#include "implicit/implicit_step.hpp"
#include "io/atomic_file.hpp"
#include "io/vtu_writer.hpp"
#include "solver/checkpoint.hpp"
#include "solver/energy.hpp"
#include "solver/explicit_step.hpp"
#include "solver/frames.hpp"
#include "solver/geostatic.hpp"
#include "solver/instability_detector.hpp"
#include "solver/memory_estimate.hpp"
#include "solver/pore_closure.hpp"
#include "solver/probes.hpp"
#include "solver/progress.hpp"
#include "solver/summary.hpp"
#include "solver/time_step_controller.hpp"
#include "solver/unstable.hpp"

namespace otm {

namespace {

// A boundary name of the scene that the mesh (of a mesh file) lacks.
void require_mesh_boundary(const Scene& scene, const Discretisation& mesh, const std::string& key,
                           const std::string& name) {
  if (mesh.boundaries.count(name)) return;
  std::string names;
  for (const auto& [known, boundary] : mesh.boundaries)
    names += (names.empty() ? "\"" : ", \"") + known + "\"";
  throw SceneError(scene.file + ": " + key + ": \"" + excerpt(name) +
                   "\" is not a boundary of the mesh; allowed " +
                   (names.empty() ? std::string("none (the mesh names no boundaries)") : names));
}

// The shape functions of the initial configuration, computed once on copies before anything
// is written: a failure there is the input's (an LME locality or a mesh the points cannot be
// solved on), so a SceneError naming lme.gamma and the geometry rather than a stopped run.
void check_initial_shape_functions(const Scene& scene, const Model& m) {
  Points points = m.state.points;
  NeighbourSearch search(
      scene.lme.search == LmeSpec::Search::kd_tree ? NeighbourSearch::Method::kd_tree
                                                   : NeighbourSearch::Method::cell_list,
      m.settings.lme.support_radius(), scene.lme.skin * m.settings.lme.support_radius());
  ShapeTable table;
  try {
    compute_shape_table(points, m.state.nodes, search, m.settings.lme, table);
  } catch (const LmeFailure& e) {
    throw SceneError(scene.file + ": lme.gamma: " + format("%.15g", scene.lme.gamma) +
                     " with geometry.spacing " + format("%.15g", scene.geometry.spacing) + ": " +
                     e.what() +
                     "; allowed a gamma and a mesh on which every point has shape functions "
                     "(a smaller gamma, or a finer or more regular mesh)");
  }
}

}  // namespace

Model prepare_model(const Scene& scene, Discretisation* mesh_out) {
  const MemoryLimit limit = memory_limit();
  // A generated mesh is estimated before it is built; a mesh file only once it is read.
  const bool mesh_file = scene.geometry.type == GeometrySpec::Type::mesh_file;
  if (!mesh_file) check_memory(scene, estimate_memory(scene), limit);
  Discretisation mesh = discretise(scene.geometry, scene.file);
  if (mesh_file) {
    check_memory(scene,
                 estimate_memory(scene, static_cast<double>(mesh.node_x.size()),
                                 static_cast<double>(mesh.point_x.size())),
                 limit);
  }
  for (std::size_t i = 0; i < scene.output.probes.size(); ++i) {
    const ProbeSpec& probe = scene.output.probes[i];
    const std::string key = "output.probes." + std::to_string(i);
    if (probe.field == "reaction") {
      require_mesh_boundary(scene, mesh, key + ".boundary", probe.boundary);
    } else if (probe.field != "base_acceleration" &&
               !contains(mesh, probe.point[0], probe.point[1])) {
      throw SceneError(scene.file + ": " + key + ".point: [" +
                       format("%g, %g", probe.point[0], probe.point[1]) +
                       "] lies outside the body; allowed: a point inside the geometry");
    }
  }
  for (const auto& [name, bc] : scene.boundaries)
    require_mesh_boundary(scene, mesh, "boundaries." + name, name);
  for (std::size_t i = 0; i < scene.loads.size(); ++i)
    require_mesh_boundary(scene, mesh, "loads." + std::to_string(i) + ".boundary",
                          scene.loads[i].boundary);
  Model m = build_model(scene, mesh);
  check_initial_shape_functions(scene, m);
  if (mesh_out) *mesh_out = std::move(mesh);
  return m;
}

namespace {

constexpr int kEnergyCheckEvery = 10;
constexpr double kTinyEnergy = 1e-30;

// The signal that asked the run to stop (SIGINT, SIGTERM), 0 while none did.
volatile std::sig_atomic_t g_stop_signal = 0;

extern "C" void request_stop(int signal) {
  g_stop_signal = signal;
}

// SIGINT and SIGTERM finish the current step for the length of a run; the previous handlers
// come back after it.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction action {};
    action.sa_handler = request_stop;
    sigemptyset(&action.sa_mask);
    sigaction(SIGINT, &action, &previous_int_);
    sigaction(SIGTERM, &action, &previous_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &previous_int_, nullptr);
    sigaction(SIGTERM, &previous_term_, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;

 private:
  struct sigaction previous_int_ {
  }, previous_term_{};
};

// One run of a scene, fresh or resumed: the model, the outputs and everything the loop carries
// from step to step. A checkpoint holds exactly the members marked (checkpoint) below, besides
// the model's state.
class TimeLoop {
 public:
  TimeLoop(const Scene& scene, const RunOptions& options, std::string dir, bool resume)
      : scene_(scene),
        options_(options),
        dir_(std::move(dir)),
        wall_start_(omp_get_wtime()),
        m_(prepare_model(scene, &mesh_)),
        probes_(scene, m_, mesh_),
        time_step_(scene.time, options.progress),
        progress_(options.progress, scene.time.end),
        implicit_(scene.solver.scheme == SolverSpec::Scheme::implicit) {
    if (implicit_) {
      implicit_settings_.newmark = {scene.solver.newmark_gamma, scene.solver.newmark_beta};
      implicit_settings_.newton.residual_tolerance = scene.solver.newton_tolerance;
      implicit_settings_.newton.increment_tolerance = scene.solver.newton_increment_tolerance;
      implicit_settings_.newton.max_iterations = scene.solver.newton_max_iterations;
      solver_ = make_umfpack_solver();
      counters_.implicit_dt = *scene.time.dt;
    }
    result_.output_dir = dir_;
    std::filesystem::create_directories(dir_);
    if (!resume) {
      // What an earlier run left here belongs to it: a resume must not pick up its checkpoint.
      for (const char* stale : {kCheckpointFile, "summary.json"})
        std::filesystem::remove(std::filesystem::path(dir_) / stale);
      probe_table_ = std::make_unique<CsvTable>(dir_ + "/probes.csv", probes_.columns());
    }
    if (scene.output.vtu)
      frames_ = std::make_unique<Frames>(dir_, mesh_, scene.output, m_.state.points.count,
                                         m_.state.nodes.count);
    next_checkpoint_time_ = scene.output.checkpoint_interval;
  }

  // The initial stage of a fresh run: the geostatic stage, the initial state and its outputs.
  void start() {
    if (scene_.geostatic) {
      geostatic_ = run_geostatic_stage(m_, scene_, mesh_, options_.progress);
      if (!geostatic_->finite) throw Unstable("non-finite values in the geostatic settling stage");
      if (!geostatic_->converged) {
        throw Unstable(
            format("geostatic settling did not converge within max_time = %g s: "
                   "max |v| = %.6g m/s, tolerance %g m/s",
                   scene_.geostatic->max_time, geostatic_->max_velocity,
                   scene_.geostatic->velocity_tolerance));
      }
      if (options_.progress) std::fprintf(stderr, "otmsoil: dynamic stage from t = 0\n");
    }
    initialise(m_);
    time_step_.start(m_);
    if (!accelerations(m_, m_.state.time, time_step_.dt()))
      throw Unstable("non-finite initial accelerations");
    energy_.start(m_);
    if (options_.observer) options_.observer(m_);
    write_probes();
    if (frames_) frames_->write(m_);
  }

  // The state and the loop's carried values from a checkpoint's body.
  void restore(BinaryReader& in) {
    load_state(in, m_.state);
    time_step_.load(in);
    energy_.load(in);
    detector_.load(in);
    probes_.load(in);
    const bool had_frames = in.get<std::uint8_t>() != 0;
    if (had_frames != static_cast<bool>(frames_))
      throw CheckpointError("the frame output (output.vtu) differs from the checkpoint's");
    if (frames_) frames_->load(in);
    in.get(counters_);
    in.get(next_checkpoint_time_);
    in.get(checkpoints_);
    in.get(wall_before_);
    if (in.get<std::uint8_t>() != 0) geostatic_ = in.get<GeostaticSummary>();
    const auto probe_bytes = in.get<std::uint64_t>();
    if (!in.finished()) throw CheckpointError("data after the last field");
    probe_table_ = std::make_unique<CsvTable>(dir_ + "/probes.csv", probes_.columns(), probe_bytes);
    // The stress resultants of the last step feed the next critical-dt estimate.
    stress_resultants(m_.state.points, !m_.settings.dry, m_.scratch);
  }

  // The time loop from the current state to time.end (or max_steps, or a stop request).
  void loop() {
    State& s = m_.state;
    const long max_steps = scene_.time.max_steps ? *scene_.time.max_steps : -1;
    const double loop_start = omp_get_wtime();
    const double seconds_before = counters_.loop_seconds;
    while (s.time < scene_.time.end * (1.0 - 1e-12) && (max_steps < 0 || s.step < max_steps)) {
      double dt = 0.0;
      if (implicit_) {
        dt = implicit_advance();
        energy_.accumulate_work(m_);
        energy_.add_numerical_dissipation(numerical_dissipation_);
      } else {
        dt = time_step_.next(m_);
        const bool finite = explicit_step(m_, dt, counters_.phase_seconds);
        energy_.accumulate_work(m_);
        if (!finite) unstable("non-finite accelerations");
      }
      counters_.point_steps += static_cast<long>(s.points.count);
      if (const auto closed = m_.settings.dry ? std::nullopt : closed_pores(s.points)) {
        const std::size_t p = *closed;
        unstable(
            format("%s has compacted to the solid's compaction point: porosity n = 1 - (1 - "
                   "n0) / J = %.3g at J = %.6g (n0 = %.3g), and a saturated mixture has no state "
                   "beyond n = 0 (README \"Guards that report\")",
                   point_label(s.points, p).c_str(), s.points.porosity[p], s.points.J[p],
                   s.points.porosity0[p]));
      }
      if (const auto alarm = detector_.check(m_.scratch.delta_ln_J)) {
        const std::size_t p = alarm->point;
        unstable(
            format("local instability at %s, J = %.4g, porosity %.3g: its volume changed by "
                   "|d ln J| = %.3g in this step, for %d steps beyond %g times its rms %.3g of "
                   "the steps before plus %g (README \"Guards that report\")",
                   point_label(s.points, p).c_str(), s.points.J[p], s.points.porosity[p],
                   alarm->value, InstabilityDetector::kPersistence, InstabilityDetector::kFactor,
                   alarm->scale, InstabilityDetector::kFloor));
      }
      if (s.step % kEnergyCheckEvery == 0) {
        energy_.update_levels(m_);
        const EnergyBalance& e = energy_.balance();
        if (!std::isfinite(e.kinetic) || !std::isfinite(e.stored)) unstable("non-finite energy");
        if (e.kinetic > scene_.solver.energy_growth_limit * e.input + kTinyEnergy) {
          unstable(format("kinetic energy %.6g J/m exceeds %g times the energy put in (%.6g J/m)",
                          e.kinetic, scene_.solver.energy_growth_limit, e.input));
        }
      }
      if (options_.observer) options_.observer(m_);
      if (s.step % scene_.output.probe_every == 0) write_probes();
      const bool last =
          s.time >= scene_.time.end * (1.0 - 1e-12) || (max_steps >= 0 && s.step >= max_steps);
      if (frames_ && frames_->due(s, last)) frames_->write(m_);
      progress_.update(s.step, s.time, dt, last);
      counters_.loop_seconds = seconds_before + omp_get_wtime() - loop_start;
      const int signal = g_stop_signal != 0                        ? static_cast<int>(g_stop_signal)
                         : s.step == options_.interrupt_after_step ? SIGINT
                                                                   : 0;
      if (signal != 0) {
        write_checkpoint_now();
        result_.status = "interrupted";
        result_.message = format(
            "interrupted by %s at step %ld, t = %.6g s; checkpoint written: "
            "otmsoil resume %s",
            signal == SIGTERM ? "SIGTERM" : "SIGINT", s.step, s.time, dir_.c_str());
        result_.exit_code = signal == SIGTERM ? kExitTerminated : kExitInterrupted;
        return;
      }
      if (!last && checkpoint_due()) write_checkpoint_now();
    }
    energy_.update_levels(m_);
    result_.status = "completed";
    result_.exit_code = kExitOk;
  }

  // The outputs of the end of a run, whatever ended it.
  RunResult finish() {
    progress_.finish();
    const State& s = m_.state;
    if (options_.progress && s.lme_extended_point_steps > 0) {
      std::fprintf(stderr,
                   "otmsoil: note: %ld point-steps (first at step %ld) fell outside the hull of "
                   "their radius neighbours and used the previous step's neighbours as well "
                   "(distorted region; summary.json lme_extended_point_steps)\n",
                   s.lme_extended_point_steps, s.lme_first_extended_step);
    }
    if (probe_table_) probe_table_->flush();
    result_.steps = s.step;
    result_.time = s.time;
    write_summary(dir_, {result_, scene_, m_, time_step_, energy_.balance(), geostatic_, probes_,
                         counters_, wall_before_ + omp_get_wtime() - wall_start_});
    return result_;
  }

  void fail(const std::string& status, const std::string& message) {
    result_.status = status;
    result_.message = message;
    result_.exit_code = kExitUnstable;
  }
  long step() const { return m_.state.step; }

 private:
  [[noreturn]] void unstable(const std::string& why) {
    throw Unstable(time_step_.unstable_message(m_.state, why));
  }

  // One implicit step of time.dt (or what remains to time.end); a step whose Newton does not
  // converge is retried with dt halved down to solver.dt_floor_fraction of time.dt, and the
  // step after a halved one tries twice its dt again. Returns the dt taken.
  double implicit_advance() {
    const State& s = m_.state;
    const double nominal = *scene_.time.dt;
    double dt = std::min(counters_.implicit_dt, scene_.time.end - s.time);
    for (;;) {
      const NewtonReport r = implicit_step(m_, dt, implicit_settings_, *solver_, workspace_,
                                           counters_.phase_seconds, numerical_dissipation_);
      counters_.newton_iterations += r.iterations;
      const std::string history = residual_history(r);
      if (r.converged) {
        if (options_.progress)
          std::fprintf(stderr,
                       "otmsoil: newton step %ld t = %.6g s dt = %.4g s: %d iterations, |R|%s N "
                       "(force scale %.3e N)\n",
                       s.step, s.time, dt, r.iterations, history.c_str(), r.force_scale);
        counters_.implicit_dt = std::min(nominal, 2.0 * dt);
        return dt;
      }
      ++counters_.newton_retries;
      if (0.5 * dt < scene_.solver.dt_floor_fraction * nominal * (1.0 - 1e-12)) {
        throw Unstable(format("run unstable at step %ld, t = %.6g s, dt = %.6g s: Newton did not "
                              "converge (%s) and dt is at its floor, solver.dt_floor_fraction = "
                              "%g of time.dt; force scale %.3e N, residual norms [N]:",
                              s.step, s.time, dt, r.failure.c_str(),
                              scene_.solver.dt_floor_fraction, r.force_scale) +
                       history);
      }
      dt *= 0.5;
    }
  }

  void write_probes() {
    probes_.sample(m_, values_);
    probe_table_->row(m_.state.time, values_);
  }

  bool checkpoint_due() {
    const Scene& sc = scene_;
    const State& s = m_.state;
    if (sc.output.checkpoint_every > 0) return s.step % sc.output.checkpoint_every == 0;
    if (sc.output.checkpoint_interval <= 0.0 || s.time < next_checkpoint_time_ * (1.0 - 1e-12))
      return false;
    while (next_checkpoint_time_ <= s.time * (1.0 + 1e-12))
      next_checkpoint_time_ += sc.output.checkpoint_interval;
    return true;
  }

  void write_checkpoint_now() {
    const double start = omp_get_wtime();
    probe_table_->flush();
    ++checkpoints_;
    BinaryWriter body;
    save_state(body, m_.state);
    time_step_.save(body);
    energy_.save(body);
    detector_.save(body);
    probes_.save(body);
    body.put(static_cast<std::uint8_t>(static_cast<bool>(frames_)));
    if (frames_) frames_->save(body);
    body.put(counters_);
    body.put(next_checkpoint_time_);
    body.put(checkpoints_);
    body.put(wall_before_ + omp_get_wtime() - wall_start_);
    body.put(static_cast<std::uint8_t>(geostatic_.has_value()));
    if (geostatic_) body.put(*geostatic_);
    body.put(probe_table_->bytes());
    const std::uint64_t bytes = write_checkpoint(dir_ + "/" + kCheckpointFile, scene_, body);
    if (options_.progress) {
      std::fprintf(stderr, "otmsoil: checkpoint at step %ld (t = %.6g s): %.3g MB in %.3g s\n",
                   m_.state.step, m_.state.time, 1e-6 * static_cast<double>(bytes),
                   omp_get_wtime() - start);
    }
  }

  const Scene& scene_;
  const RunOptions& options_;
  std::string dir_;
  double wall_start_;
  Discretisation mesh_;
  Model m_;
  Probes probes_;  // (checkpoint: the warm starts)
  std::unique_ptr<CsvTable> probe_table_;
  std::unique_ptr<Frames> frames_;  // (checkpoint: frame lists, next frame time)
  TimeStepController time_step_;    // (checkpoint)
  EnergyMonitor energy_;            // (checkpoint)
  InstabilityDetector detector_;    // (checkpoint)
  Progress progress_;
  RunCounters counters_;                       // (checkpoint)
  std::optional<GeostaticSummary> geostatic_;  // (checkpoint)
  double next_checkpoint_time_ = 0.0;          // (checkpoint)
  long checkpoints_ = 0;                       // (checkpoint)
  double wall_before_ = 0.0;                   // (checkpoint: wall time of earlier parts)
  bool implicit_;
  ImplicitSettings implicit_settings_;
  std::unique_ptr<LinearSolver> solver_;
  NewtonWorkspace workspace_;
  double numerical_dissipation_ = 0.0;  // of the last implicit step
  std::vector<double> values_;
  RunResult result_;
};

RunResult run_loop(TimeLoop& loop, const std::function<void()>& begin) {
  StopSignals signals;
  try {
    begin();
    loop.loop();
  } catch (const Unstable& e) {
    loop.fail("unstable", e.what());
  } catch (const LmeFailure& e) {
    loop.fail("lme_failure",
              std::string("run stopped at step ") + std::to_string(loop.step()) + ": " + e.what());
  }
  return loop.finish();
}

}  // namespace

RunResult run_scene(const Scene& scene, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const std::string dir = options.output_dir.empty() ? "output/" + scene.name : options.output_dir;
  TimeLoop loop(scene, options, dir, false);  // may throw SceneError: nothing written yet
  return run_loop(loop, [&] { loop.start(); });
}

RunResult resume_run(const std::string& output_dir, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const std::string path = output_dir + "/" + kCheckpointFile;
  std::string bytes;
  std::size_t body = 0;
  CheckpointScene saved;
  try {
    saved = read_checkpoint(path, bytes, body);
  } catch (const CheckpointError& e) {
    throw SceneError(e.what());
  }
  const Scene scene = parse_scene(saved.scene_json, saved.scene_file);
  TimeLoop loop(scene, options, output_dir, true);
  BinaryReader in(bytes.data() + body, bytes.size() - body, path);
  try {
    loop.restore(in);
  } catch (const CheckpointError& e) {
    throw SceneError(path + ": " + e.what() + "; allowed a checkpoint of this scene and build");
  }
  if (options.progress)
    std::fprintf(stderr, "otmsoil: resumed %s at step %ld\n", output_dir.c_str(), loop.step());
  return run_loop(loop, [] {});
}

}  // namespace otm
