#include "app/time_loop.hpp"

#include <omp.h>

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <utility>

#include "app/checkpoint.hpp"
#include "app/stop_signals.hpp"
#include "core/format.hpp"
#include "schemes/explicit/explicit_scheme.hpp"
#include "schemes/implicit/implicit_scheme.hpp"
#include "step/phases.hpp"
#include "step/return_map_failure.hpp"
#include "step/unstable.hpp"

namespace otm {

std::unique_ptr<Scheme> make_scheme(const Scene& scene, bool progress) {
  if (scene.solver.scheme == SolverSpec::Scheme::implicit)
    return std::make_unique<ImplicitScheme>(scene, progress);
  return std::make_unique<ExplicitScheme>(scene.time, progress);
}

TimeLoop::TimeLoop(const Scene& scene, const RunOptions& options, std::string dir, bool resume)
    : scene_(scene),
      options_(options),
      dir_(std::move(dir)),
      wall_start_(omp_get_wtime()),
      m_(prepare_model(scene, &mesh_)),
      scheme_(make_scheme(scene, options.progress)),
      probes_(scene, m_, mesh_),
      guards_(scene.solver.energy_growth_limit),
      progress_(options.progress, scene.time.end) {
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

void TimeLoop::start() {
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
    // Counted over the loop's point-steps, as the loop's seconds are.
    m_.state.reused_point_steps = 0;
  }
  initialise(m_);
  const double dt = scheme_->start(m_);
  if (!accelerations(m_, m_.state.time, dt)) throw Unstable("non-finite initial accelerations");
  energy_.start(m_);
  if (options_.observer) options_.observer(m_);
  write_probes();
  if (frames_) frames_->write(m_);
}

template <class Archive, class Self>
void TimeLoop::fields(Archive& ar, Self& self, CheckpointExtras& extras) {
  state_fields(ar, self.m_.state);
  ar.part(*self.scheme_);
  ar.part(self.energy_);
  ar.part(self.guards_);
  ar.part(self.probes_);
  ar(extras.frames);
  if constexpr (Archive::loading) {
    if (extras.frames != static_cast<bool>(self.frames_))
      throw CheckpointError("the frame output (output.vtu) differs from the checkpoint's");
  }
  if (self.frames_) ar.part(*self.frames_);
  ar(self.counters_, self.next_checkpoint_time_, self.checkpoints_, extras.wall_seconds,
     self.geostatic_, extras.probe_bytes);
}

void TimeLoop::restore(BinaryReader& in) {
  ArchiveReader ar(in);
  CheckpointExtras extras;
  fields(ar, *this, extras);
  if (!ar.finished()) throw CheckpointError("data after the last field");
  wall_before_ = extras.wall_seconds;
  probe_table_ =
      std::make_unique<CsvTable>(dir_ + "/probes.csv", probes_.columns(), extras.probe_bytes);
  rebuild_caches(m_);
}

bool TimeLoop::finished() const {
  const State& s = m_.state;
  const long max_steps = scene_.time.max_steps ? *scene_.time.max_steps : -1;
  return s.time >= scene_.time.end * (1.0 - 1e-12) || (max_steps >= 0 && s.step >= max_steps);
}

void TimeLoop::loop() {
  const double loop_start = omp_get_wtime();
  const double seconds_before = counters_.loop_seconds;
  while (!finished()) {
    const StepReport step = advance();
    account(step);
    guard(step);
    const bool last = finished();
    write_outputs(last, step.dt);
    counters_.loop_seconds = seconds_before + omp_get_wtime() - loop_start;
    if (const int signal = stop_request()) return interrupt(signal);
    if (!last && checkpoint_due()) write_checkpoint_now();
  }
  energy_.update_levels(m_);
  result_.status = "completed";
  result_.exit_code = kExitOk;
}

StepReport TimeLoop::advance() {
  try {
    return scheme_->advance(m_, counters_.phase_seconds);
  } catch (const NonFinitePosition& e) {
    throw Unstable(scheme_->unstable_message(m_.state, non_finite_node(e.node)));
  } catch (const ReturnMapFailure& e) {
    throw Unstable(scheme_->unstable_message(m_.state, e.what()));
  }
}

std::string TimeLoop::non_finite_node(std::size_t a) const {
  static const char* kDofs[] = {"u_x", "u_y", "w_x", "w_y"};
  std::string moved_by;
  for (int d = 0; d < 4; ++d) {
    if (!m_.boundaries.prescribed(d, a)) continue;
    const int k = m_.boundaries.prescribed_index[d][a];
    if (k >= 0)
      moved_by += (moved_by.empty() ? "; its " : ", its ") + std::string(kDofs[d]) +
                  " is prescribed by " + m_.boundaries.prescribed_velocities[k].key;
  }
  return format("node %zu (initially at (%.6g, %.6g)) has moved to a non-finite position%s", a,
                m_.state.nodes.x0[a], m_.state.nodes.y0[a], moved_by.c_str());
}

void TimeLoop::account(const StepReport& step) {
  timed(counters_.phase_seconds, kEnergy, [&] {
    energy_.accumulate_work(m_);
    energy_.add_numerical_dissipation(step.numerical_dissipation);
  });
  counters_.point_steps += static_cast<long>(m_.state.points.count);
}

void TimeLoop::guard(const StepReport& step) {
  PhaseSeconds& seconds = counters_.phase_seconds;
  timed(seconds, kGuards, [&] { guards_.check_step(m_, *scheme_, step); });
  if (m_.state.step % kEnergyCheckEvery == 0) {
    timed(seconds, kEnergy, [&] { energy_.update_levels(m_); });
    timed(seconds, kGuards, [&] { guards_.check_energy(energy_.balance(), *scheme_, m_.state); });
  }
}

void TimeLoop::write_outputs(bool last, double dt) {
  const State& s = m_.state;
  PhaseSeconds& seconds = counters_.phase_seconds;
  if (options_.observer) options_.observer(m_);
  if (s.step % scene_.output.probe_every == 0) timed(seconds, kProbes, [&] { write_probes(); });
  if (frames_ && frames_->due(s, last)) timed(seconds, kFrames, [&] { frames_->write(m_); });
  timed(seconds, kProgress, [&] { progress_.update(s.step, s.time, dt, last); });
}

int TimeLoop::stop_request() const {
  if (const int signal = requested_stop_signal()) return signal;
  return m_.state.step == options_.interrupt_after_step ? SIGINT : 0;
}

void TimeLoop::interrupt(int signal) {
  write_checkpoint_now();
  result_.status = "interrupted";
  result_.message =
      format("interrupted by %s at step %ld, t = %.6g s; checkpoint written: otmsoil resume %s",
             signal == SIGTERM ? "SIGTERM" : "SIGINT", m_.state.step, m_.state.time, dir_.c_str());
  result_.exit_code = signal == SIGTERM ? kExitTerminated : kExitInterrupted;
}

RunResult TimeLoop::finish() {
  progress_.finish();
  const State& s = m_.state;
  if (options_.progress && s.reconnect_fallback_point_steps > 0) {
    std::fprintf(stderr,
                 "otmsoil: note: %ld point-steps (first at step %ld) fell outside the hull of "
                 "their radius neighbours and used the previous step's neighbours as well "
                 "(distorted region; summary.json reconnect_fallback_point_steps)\n",
                 s.reconnect_fallback_point_steps, s.first_reconnect_fallback_step);
  }
  if (probe_table_) probe_table_->flush();
  result_.steps = s.step;
  result_.time = s.time;
  write_summary(dir_,
                {result_, scene_, m_, *scheme_, energy_.balance(), geostatic_, probes_, counters_,
                 wall_before_ + omp_get_wtime() - wall_start_, guards_.smallest_porosity()});
  return result_;
}

void TimeLoop::fail(const std::string& status, const std::string& message) {
  result_.status = status;
  result_.message = message;
  result_.exit_code = kExitUnstable;
}

void TimeLoop::write_probes() {
  probes_.sample(m_, values_);
  probe_table_->row(m_.state.time, values_);
}

bool TimeLoop::checkpoint_due() {
  const OutputSpec& out = scene_.output;
  const State& s = m_.state;
  if (out.checkpoint_every > 0) return s.step % out.checkpoint_every == 0;
  if (out.checkpoint_interval <= 0.0 || s.time < next_checkpoint_time_ * (1.0 - 1e-12))
    return false;
  while (next_checkpoint_time_ <= s.time * (1.0 + 1e-12))
    next_checkpoint_time_ += out.checkpoint_interval;
  return true;
}

void TimeLoop::write_checkpoint_now() {
  const double start = omp_get_wtime();
  probe_table_->flush();
  ++checkpoints_;
  BinaryWriter body;
  ArchiveWriter ar(body);
  CheckpointExtras extras{static_cast<bool>(frames_), wall_before_ + omp_get_wtime() - wall_start_,
                          probe_table_->bytes()};
  fields(ar, std::as_const(*this), extras);
  const std::uint64_t bytes = write_checkpoint(dir_ + "/" + kCheckpointFile, scene_, body);
  if (options_.progress) {
    std::fprintf(stderr, "otmsoil: checkpoint at step %ld (t = %.6g s): %.3g MB in %.3g s\n",
                 m_.state.step, m_.state.time, 1e-6 * static_cast<double>(bytes),
                 omp_get_wtime() - start);
  }
  counters_.phase_seconds[kCheckpoint] += omp_get_wtime() - start;
}

}  // namespace otm
