#include "solver/run.hpp"

#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>

#include "core/peak_memory.hpp"
#include "io/vtu_writer.hpp"
#include "physics/dynamic_regime.hpp"
#include "physics/mixture.hpp"
#include "solver/critical_dt.hpp"
#include "solver/drainage_path.hpp"
#include "solver/energy.hpp"
#include "solver/explicit_step.hpp"
#include "solver/geostatic.hpp"
#include "solver/instability_detector.hpp"
#include "solver/memory_estimate.hpp"
#include "solver/probes.hpp"

namespace otm {

namespace {

constexpr int kFirstPowerIterations = 60;
constexpr int kUpdatePowerIterations = 10;
constexpr int kStiffenedPowerIterations = 30;
// Re-estimate dt_crit once the largest tr J^-1 of the points has grown this much since the
// last estimate (a distorting point, see the time loop).
constexpr double kMetricGrowthForNewDt = 1.25;
// A time step below kLowDtFraction of the first one is reported (log and summary.json, naming
// the point with the largest tr J^-1); below kSmallestDtFraction the run stops as unstable.
constexpr double kLowDtFraction = 0.1;
constexpr double kSmallestDtFraction = 1e-2;
constexpr int kEnergyCheckEvery = 10;
// Re-estimate dt_crit early once some point's volume has changed this much since the last
// estimate (nodes crowd together under compression and Q = K_w / n grows as n falls).
constexpr double kVolumeChangeForNewDt = 0.05;

class Unstable : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// ---- VTU frames --------------------------------------------------------------------------

class Frames {
 public:
  Frames(const std::string& dir, const Discretisation& mesh, std::size_t np, std::size_t nn)
      : points_(dir, "points"), nodes_(dir, "nodes"), triangles_(mesh.triangles) {
    for (Array* a : {&dx_, &dy_, &vx_, &vy_, &anisotropy_}) a->assign(np, 0.0);
    for (Array* a : {&excess_, &zero_}) a->assign(std::max(np, nn), 0.0);
  }

  void write(const Model& m) {
    const Points& p = m.state.points;
    const Nodes& n = m.state.nodes;
    const std::size_t np = p.count;
    for (std::size_t i = 0; i < np; ++i) {
      dx_[i] = p.x[i] - p.x0[i];
      dy_[i] = p.y[i] - p.y0[i];
      const auto v = point_velocity(m.state, i);
      vx_[i] = v[0];
      vy_[i] = v[1];
      excess_[i] = p.pore_pressure[i] - p.pore_pressure0[i];
      anisotropy_[i] = m.settings.lme.metric == LmeMetric::isotropic
                           ? 1.0
                           : Metric{p.metric_xx[i], p.metric_xy[i], p.metric_yy[i]}.anisotropy();
    }
    const double* z = zero_.data();
    points_.write(
        m.state.time, np, p.x.data(), p.y.data(),
        {{"displacement", {dx_.data(), dy_.data(), z}},
         {"velocity", {vx_.data(), vy_.data(), z}},
         {"effective_stress",
          {p.sxx.data(), p.sxy.data(), z, p.sxy.data(), p.syy.data(), z, z, z, p.szz.data()}},
         {"pore_pressure", {p.pore_pressure.data()}},
         {"excess_pore_pressure", {excess_.data()}},
         {"J", {p.J.data()}},
         {"porosity", {p.porosity.data()}},
         {"volume", {p.volume.data()}},
         {"plastic_strain", {p.plastic_strain.data()}},
         {"cohesion", {p.cohesion.data()}},
         {"metric_anisotropy", {anisotropy_.data()}}});
    nodes_.write(m.state.time, n.count, n.x.data(), n.y.data(),
                 {{"u", {n.ux.data(), n.uy.data(), z}},
                  {"w", {n.wx.data(), n.wy.data(), z}},
                  {"velocity_u", {n.vx.data(), n.vy.data(), z}},
                  {"velocity_w", {n.wvx.data(), n.wvy.data(), z}},
                  {"reaction_u", {n.reaction[kUx].data(), n.reaction[kUy].data(), z}},
                  {"reaction_w", {n.reaction[kWx].data(), n.reaction[kWy].data(), z}}},
                 &triangles_);
  }

 private:
  VtuSeries points_, nodes_;
  std::vector<std::array<int, 3>> triangles_;
  Array dx_, dy_, vx_, vy_, excess_, zero_, anisotropy_;
};

// ---- progress ----------------------------------------------------------------------------

class Progress {
 public:
  Progress(bool enabled, double end) : enabled_(enabled), end_(end), tty_(isatty(2) != 0) {
    start_ = last_ = omp_get_wtime();
  }
  void update(long step, double t, double dt, bool force = false) {
    if (!enabled_) return;
    const double now = omp_get_wtime();
    const double every = tty_ ? 0.25 : 10.0;
    if (!force && now - last_ < every) return;
    last_ = now;
    const double elapsed = now - start_;
    const double eta = t > 0.0 ? elapsed * (end_ - t) / t : 0.0;
    std::fprintf(stderr,
                 "%sstep %ld  t = %.6g s (%.1f%%)  dt = %.3e s  elapsed %.1f s  ETA %.1f s%s",
                 tty_ ? "\r" : "otmsoil: ", step, t, 100.0 * t / end_, dt, elapsed,
                 std::max(0.0, eta), tty_ ? "   " : "\n");
    std::fflush(stderr);
  }
  void finish() {
    if (enabled_ && tty_) std::fputc('\n', stderr);
  }

 private:
  bool enabled_;
  double end_;
  bool tty_;
  double start_, last_;
};

// max_i |a_i / b_i - 1|; a max, so the result does not depend on the thread count.
double largest_relative_change(const Array& a, const Array& b) {
  double largest = 0.0;
  const long n = static_cast<long>(a.size());
#pragma omp parallel for schedule(static) reduction(max : largest)
  for (long i = 0; i < n; ++i) largest = std::max(largest, std::abs(a[i] / b[i] - 1.0));
  return largest;
}

template <class... Args>
std::string format(const char* fmt, Args... args) {
  char buffer[512];
  std::snprintf(buffer, sizeof buffer, fmt, args...);
  return buffer;
}

}  // namespace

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

RunResult run_scene(const Scene& scene, const RunOptions& options) {
  if (options.threads > 0) omp_set_num_threads(options.threads);
  const double wall_start = omp_get_wtime();
  Discretisation mesh;
  Model m = prepare_model(scene, &mesh);  // may throw SceneError: nothing written yet

  RunResult result;
  result.output_dir = options.output_dir.empty() ? "output/" + scene.name : options.output_dir;
  std::filesystem::create_directories(result.output_dir);
  const std::string dir = result.output_dir;

  Probes probes(scene, m, mesh);
  CsvTable probe_table(dir + "/probes.csv", probes.columns());
  std::unique_ptr<Frames> frames;
  if (scene.output.vtu)
    frames = std::make_unique<Frames>(dir, mesh, m.state.points.count, m.state.nodes.count);

  CriticalTimeStep critical;
  EnergyMonitor energy;
  PhaseSeconds seconds{};
  Progress progress(options.progress, scene.time.end);
  std::vector<double> values;
  double dt = 0.0, first_dt = 0.0, smallest_dt_fraction = 1.0;
  struct LowTimeStep {
    long step;
    double time, dt;
    int point;
    double x, y;
  };
  std::optional<LowTimeStep> low_dt;
  InstabilityDetector detector;
  double loop_seconds = 0.0;
  long point_steps = 0;

  auto choose_dt = [&]() {
    return scene.time.dt ? *scene.time.dt : scene.time.cfl * critical.last();
  };
  auto write_probes = [&]() {
    probes.sample(m, values);
    probe_table.row(m.state.time, values);
  };

  const double tiny_energy = 1e-30;
  std::optional<GeostaticSummary> geostatic;
  try {
    if (scene.geostatic) {
      geostatic = run_geostatic_stage(m, scene, mesh, options.progress);
      if (!geostatic->finite) throw Unstable("non-finite values in the geostatic settling stage");
      if (!geostatic->converged) {
        throw Unstable(
            format("geostatic settling did not converge within max_time = %g s: "
                   "max |v| = %.6g m/s, tolerance %g m/s",
                   scene.geostatic->max_time, geostatic->max_velocity,
                   scene.geostatic->velocity_tolerance));
      }
      if (options.progress) std::fprintf(stderr, "otmsoil: dynamic stage from t = 0\n");
    }
    initialise(m);
    critical.estimate(m, kFirstPowerIterations, true);
    Array J_at_estimate = m.state.points.J;
    double metric_at_estimate = m.state.shape.stiffest.inverse_metric_trace;
    dt = choose_dt();
    first_dt = dt;
    if (!accelerations(m, m.state.time, dt)) throw Unstable("non-finite initial accelerations");
    energy.start(m);
    if (options.observer) options.observer(m);
    write_probes();
    if (frames) frames->write(m);

    double next_frame_time = scene.output.interval;
    const long max_steps = scene.time.max_steps ? *scene.time.max_steps : -1;
    const double loop_start = omp_get_wtime();
    while (m.state.time < scene.time.end * (1.0 - 1e-12) &&
           (max_steps < 0 || m.state.step < max_steps)) {
      const bool volume_changed =
          m.state.step % kEnergyCheckEvery == 0 &&
          largest_relative_change(m.state.points.J, J_at_estimate) > kVolumeChangeForNewDt;
      // Where the points distort (a point nearing the edge of its neighbours' hull, as beside
      // a footing edge) the LME gradients, and omega_max with them, can grow within a few
      // steps: a critical dt 10 steps old let the drained footing at h = 0.15 m blow up. The
      // largest tr J^-1 of the points (shape_table.hpp) tracks that growth every step: dt
      // shrinks with it, and a growth by kMetricGrowthForNewDt calls a new estimate.
      const double metric = m.state.shape.stiffest.inverse_metric_trace;
      const bool stiffened = metric > kMetricGrowthForNewDt * metric_at_estimate;
      if (m.state.step > 0 &&
          (m.state.step % scene.time.critical_dt_every == 0 || volume_changed || stiffened)) {
        critical.estimate(m, stiffened ? kStiffenedPowerIterations : kUpdatePowerIterations,
                          stiffened);
        J_at_estimate = m.state.points.J;
        metric_at_estimate = metric;
        dt = choose_dt();
      }
      const double dt_scale =
          metric > metric_at_estimate ? std::sqrt(metric_at_estimate / metric) : 1.0;
      const double free_dt = scene.time.dt ? dt : dt * dt_scale;
      const double step_dt = std::min(free_dt, scene.time.end - m.state.time);
      auto unstable = [&](const std::string& why) {
        throw Unstable("run unstable at step " + std::to_string(m.state.step) + ", " +
                       format("t = %.6g s, dt = %.6g s, critical dt = %.6g s: ", m.state.time,
                              step_dt, critical.last() * dt_scale) +
                       why);
      };
      const int stiffest = m.state.shape.stiffest.point;
      // Formatted only for the messages below, not every step.
      const auto stiffest_point = [&] {
        return stiffest < 0 ? std::string("no point")
                            : format("material point %d at (%.6g, %.6g)", stiffest,
                                     m.state.points.x[stiffest], m.state.points.y[stiffest]);
      };
      if (!(free_dt >= kSmallestDtFraction * first_dt)) {
        unstable(
            format("the time step fell below %g of the first step's %.6g s, with the "
                   "largest LME gradients (tr J^-1) at %s: its support has degenerated",
                   kSmallestDtFraction, first_dt, stiffest_point().c_str()));
      }
      smallest_dt_fraction = std::min(smallest_dt_fraction, free_dt / first_dt);
      if (free_dt < kLowDtFraction * first_dt && !low_dt) {
        low_dt = LowTimeStep{m.state.step,
                             m.state.time,
                             free_dt,
                             stiffest,
                             stiffest < 0 ? 0.0 : m.state.points.x[stiffest],
                             stiffest < 0 ? 0.0 : m.state.points.y[stiffest]};
        if (options.progress) {
          std::fprintf(stderr,
                       "otmsoil: warning: at step %ld (t = %.6g s) the time step %.6g s is below "
                       "%g of the first; the largest LME gradients are at %s "
                       "(summary.json low_dt)\n",
                       m.state.step, m.state.time, free_dt, kLowDtFraction,
                       stiffest_point().c_str());
        }
      }
      const bool finite = explicit_step(m, step_dt, seconds);
      point_steps += static_cast<long>(m.state.points.count);
      energy.accumulate_work(m);
      if (!finite) unstable("non-finite accelerations");
      if (const auto alarm = detector.check(m.scratch.delta_ln_J)) {
        const std::size_t p = alarm->point;
        unstable(
            format("local instability at material point %zu at (%.6g, %.6g): its volume "
                   "changed by |d ln J| = %.3g in this step, for %d steps beyond %g times "
                   "its rms %.3g of the steps before plus %g (README \"Guards that report\")",
                   p, m.state.points.x[p], m.state.points.y[p], alarm->value,
                   InstabilityDetector::kPersistence, InstabilityDetector::kFactor, alarm->scale,
                   InstabilityDetector::kFloor));
      }
      if (m.state.step % kEnergyCheckEvery == 0) {
        energy.update_levels(m);
        const EnergyBalance& e = energy.balance();
        if (!std::isfinite(e.kinetic) || !std::isfinite(e.stored)) unstable("non-finite energy");
        if (e.kinetic > scene.solver.energy_growth_limit * e.input + tiny_energy) {
          unstable(
              format("kinetic energy %.6g J/m exceeds %g times the energy put in "
                     "(%.6g J/m)",
                     e.kinetic, scene.solver.energy_growth_limit, e.input));
        }
      }
      if (options.observer) options.observer(m);
      if (m.state.step % scene.output.probe_every == 0) write_probes();
      const bool last = m.state.time >= scene.time.end * (1.0 - 1e-12) ||
                        (max_steps >= 0 && m.state.step >= max_steps);
      bool frame_due = false;
      if (scene.output.every > 0) {
        frame_due = m.state.step % scene.output.every == 0;
      } else if (m.state.time >= next_frame_time * (1.0 - 1e-12)) {
        frame_due = true;
        while (next_frame_time <= m.state.time * (1.0 + 1e-12))
          next_frame_time += scene.output.interval;
      }
      if (frames && (frame_due || last)) frames->write(m);
      progress.update(m.state.step, m.state.time, step_dt, last);
    }
    loop_seconds = omp_get_wtime() - loop_start;
    energy.update_levels(m);
    result.status = "completed";
    result.exit_code = kExitOk;
  } catch (const Unstable& e) {
    result.status = "unstable";
    result.message = e.what();
    result.exit_code = kExitUnstable;
  } catch (const LmeFailure& e) {
    result.status = "lme_failure";
    result.message =
        std::string("run stopped at step ") + std::to_string(m.state.step) + ": " + e.what();
    result.exit_code = kExitUnstable;
  }
  progress.finish();
  if (options.progress && m.state.lme_extended_point_steps > 0) {
    std::fprintf(stderr,
                 "otmsoil: note: %ld point-steps (first at step %ld) fell outside the hull of "
                 "their radius neighbours and used the previous step's neighbours as well "
                 "(distorted region; summary.json lme_extended_point_steps)\n",
                 m.state.lme_extended_point_steps, m.state.lme_first_extended_step);
  }
  probe_table.flush();
  result.steps = m.state.step;
  result.time = m.state.time;

  const EnergyBalance& e = energy.balance();
  nlohmann::ordered_json summary;
  summary["status"] = result.status;
  summary["message"] = result.message;
  summary["scene"] = scene.file;
  summary["steps"] = m.state.step;
  summary["time"] = m.state.time;
  summary["dt"] = dt;
  summary["dt_first"] = first_dt;
  summary["dt_critical"] = critical.last();
  summary["dt_critical_estimates"] = critical.estimates();
  summary["dt_smallest_fraction"] = smallest_dt_fraction;
  if (low_dt) {
    summary["low_dt"] = {{"step", low_dt->step},   {"time", low_dt->time}, {"dt", low_dt->dt},
                         {"point", low_dt->point}, {"x", low_dt->x},       {"y", low_dt->y}};
  } else {
    summary["low_dt"] = nullptr;
  }
  summary["points"] = m.state.points.count;
  summary["nodes"] = m.state.nodes.count;
  summary["threads"] = omp_get_max_threads();
  summary["wall_seconds"] = omp_get_wtime() - wall_start;
  summary["peak_memory_bytes"] = peak_resident_bytes();
  summary["loop_seconds"] = loop_seconds;
  const double point_steps_done = static_cast<double>(point_steps);
  summary["point_steps_per_second"] = loop_seconds > 0 ? point_steps_done / loop_seconds : 0.0;
  summary["ns_per_point_step"] = point_steps > 0 ? 1e9 * loop_seconds / point_steps_done : 0.0;
  nlohmann::ordered_json phases;
  for (int k = 0; k < kPhaseCount; ++k) phases[kPhaseNames[k]] = seconds[k];
  summary["phase_seconds"] = phases;
  summary["neighbour_rebuilds"] = m.state.search.rebuilds();
  summary["lme_extended_point_steps"] = m.state.lme_extended_point_steps;
  summary["lme_first_extended_step"] = m.state.lme_first_extended_step;
  summary["energy"] = {{"kinetic", e.kinetic},
                       {"stored", e.stored},
                       {"drag_dissipation", e.drag_dissipation},
                       {"plastic_dissipation", e.plastic_dissipation},
                       {"damping_dissipation", e.damping_dissipation},
                       {"external_work", e.external_work},
                       {"initial_pore_pressure_work", e.initial_pore_pressure_work},
                       {"absorbed", e.absorbed},
                       {"initial", e.initial},
                       {"residual", e.residual()},
                       {"budget", e.input},
                       {"level", e.level()},
                       {"balance_error", e.relative_error()},
                       {"balance_error_level", e.level_error()}};
  if (geostatic) {
    summary["initial_state"] = {{"type", "geostatic"},
                                {"water_table", geostatic->water_table},
                                {"K0", geostatic->K0},
                                {"converged", geostatic->converged},
                                {"settling_steps", geostatic->settling_steps},
                                {"settling_time", geostatic->settling_time},
                                {"min_time", geostatic->min_time},
                                {"max_velocity", geostatic->max_velocity},
                                {"dt", geostatic->dt}};
  }
  summary["probes"] = probes.summary(m);
  std::ofstream(dir + "/summary.json") << summary.dump(2) << "\n";
  return result;
}

std::string dynamic_regime_report(const Scene& scene, const Derived& d, double drainage_length) {
  std::ostringstream out;
  char buffer[512];
  out << "Dynamic regime (Zienkiewicz, Chang & Bettess 1980; reference validation.md §2.1)\n";
  const LoadingRate rate = loading_rate(scene);
  std::snprintf(buffer, sizeof buffer,
                "  omega: the fastest loading, %s\n"
                "    (2 pi f for a harmonic load, 1 / duration for a ramp or half-cosine,\n"
                "     1 / time.end for a step)\n"
                "  H: the longest drainage path, the largest distance from a node to the nearest\n"
                "    drained boundary (a boundary whose normal w component is free)\n",
                rate.source.c_str());
  out << buffer;
  auto line = [&](const char* label, double value, const char* unit) {
    std::snprintf(buffer, sizeof buffer, "  %-44s %14.6g %s\n", label, value, unit);
    out << buffer;
  };
  line("omega", rate.omega, "rad/s");
  if (!std::isfinite(drainage_length)) {
    out << "  H: no drained boundary (all boundaries impervious): undrained, no zone\n";
    return out.str();
  }
  line("H", drainage_length, "m");
  const DynamicRegime r = dynamic_regime(d, scene.water, rate.omega, drainage_length);
  if (!(rate.omega > 0.0 && std::isfinite(rate.omega) && std::isfinite(r.pi1) &&
        std::isfinite(r.pi2) && std::isfinite(r.pi1 * r.pi2)))
    throw SceneError(scene.file + ": " + rate.key + ": gives omega = " +
                     format("%g rad/s, Pi1 = %g, Pi2 = %g", rate.omega, r.pi1, r.pi2) +
                     "; allowed a loading rate for which omega, Pi1 and Pi2 are finite");
  line("Pi1 = k rho V_c^2 / (rho_w g omega H^2)", r.pi1, "");
  line("Pi2 = omega^2 H^2 / V_c^2", r.pi2, "");
  line("Pi1 Pi2", r.pi1 * r.pi2, "");
  std::snprintf(buffer, sizeof buffer,
                "  zone %s\n"
                "    thresholds: III if Pi2 >= %g and Pi1 >= %g; I if Pi2 < %g and\n"
                "    Pi1 Pi2 < %g; II otherwise\n",
                zone_name(r.zone), kZoneThreePi2, kZoneThreePi1, kZoneOnePi2, kZoneOnePi1Pi2);
  out << buffer;
  return out.str();
}

std::string check_report(const Scene& scene) {
  const Derived d = derive(scene);
  Discretisation mesh;
  Model m = prepare_model(scene, &mesh);
  initialise(m);
  CriticalTimeStep critical;
  const double dt_crit = critical.estimate(m, kFirstPowerIterations);
  if (!(dt_crit > 0.0 && std::isfinite(dt_crit)))
    throw SceneError(scene.file + ": geometry: " + format("%g", dt_crit) +
                     " s is the critical time step of the power iteration; allowed a scene "
                     "whose critical time step is finite and > 0");
  const double dt = scene.time.dt ? *scene.time.dt : scene.time.cfl * dt_crit;
  if (!(scene.time.end / dt <= kMaxSteps))
    throw SceneError(scene.file + ": time.end: " +
                     format("%.15g s is %g steps of %g s (time.cfl x critical dt); allowed at "
                            "most %g steps",
                            scene.time.end, scene.time.end / dt, dt, kMaxSteps));
  std::ostringstream out;
  auto line = [&](const char* label, double value, const char* unit) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer, "  %-44s %14.6g %s\n", label, value, unit);
    out << buffer;
  };
  out << scene.file << ": scene is valid\n";
  out << "Skeleton\n";
  line("Lame lambda", d.lame_lambda, "Pa");
  line("shear modulus G", d.shear_modulus, "Pa");
  line("bulk modulus K", d.bulk_modulus, "Pa");
  line("Poisson ratio", d.poisson_ratio, "");
  line("drained constrained modulus D = lambda + 2G", d.constrained_modulus, "Pa");
  if (scene.has_water) {
    out << "Mixture\n";
    line("storage modulus Q", d.storage_modulus, "Pa");
    line("undrained constrained modulus D + Q", d.undrained_modulus, "Pa");
    line("mixture density rho", d.mixture_density, "kg/m^3");
    line("undrained P-wave speed V_c", d.undrained_wave_speed, "m/s");
    line("shear wave speed", d.shear_wave_speed, "m/s");
    line("Biot fast wave speed (drag-free)", d.biot_fast_speed, "m/s");
    line("Biot slow wave speed (drag-free)", d.biot_slow_speed, "m/s");
    line("consolidation coefficient c_v", d.consolidation_coefficient, "m^2/s");
    line("drag coefficient rho_w g / k", d.drag, "Pa s/m^2");
    line("drag rate alpha", d.drag_rate, "1/s");
    line("fully explicit drag limit 2/alpha", 2.0 / d.drag_rate, "s");
    out << dynamic_regime_report(scene, d, longest_drainage_path(m, mesh));
  } else {
    out << "Dry skeleton (no \"water\" block): no fluid is modelled, single-phase run\n";
    line("dry density (1 - n) rho_s", d.mixture_density, "kg/m^3");
    line("P-wave speed sqrt(D / rho)", d.undrained_wave_speed, "m/s");
    line("shear wave speed", d.shear_wave_speed, "m/s");
    out << "Dynamic regime (Zienkiewicz zones)\n"
           "  no fluid is modelled: Pi1, Pi2 and the zone do not apply\n";
  }
  out << "Discretisation\n";
  line("nodes", static_cast<double>(m.state.nodes.count), "");
  line("material points", static_cast<double>(m.state.points.count), "");
  line("node spacing h", m.settings.lme.spacing, "m");
  line("LME support radius", m.settings.lme.support_radius(), "m");
  line("mean neighbours per point",
       static_cast<double>(m.state.shape.entries()) / static_cast<double>(m.state.points.count),
       "");
  out << "Time step\n";
  line("critical dt (power iteration)", dt_crit, "s");
  line("h / V_fast", m.settings.lme.spacing / d.biot_fast_speed, "s");
  line("dt used", dt, "s");
  if (scene.has_water) {
    if (!std::isfinite(d.drag_rate * dt))
      throw SceneError(scene.file + ": " + (scene.time.dt ? "time.dt" : "time.end") + ": " +
                       format("alpha dt = %g x %g s is not finite; allowed a time step for "
                              "which it is",
                              d.drag_rate, dt));
    line("alpha dt", d.drag_rate * dt, "");
  }
  line("steps to time.end", std::ceil(scene.time.end / dt), "");
  return out.str();
}

}  // namespace otm
