// Checkpoint and resume (README "Checkpoint and resume"): a run interrupted after any step and
// resumed, on the other thread count, writes what the uninterrupted run writes, byte for byte:
// probes.csv, every frame and collection file, and summary.json (wall times and threads
// aside). The interruptions sit where hidden state matters most: right before and right after
// a re-estimate of the critical time step (the power iteration's warm start), right after a
// rebuild of the neighbour bins, in the plastic flow of the footing (the return-mapping state
// and the reconnect fallback's previous neighbours) and in the dynamic stage of the embankment
// (after the geostatic stage, with its dashpots, tied sides and base shaking).
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

#include "app/checkpoint.hpp"
#include "app/run.hpp"
#include "scene/scene.hpp"
#include "support/cam_clay_block.hpp"
#include "support/command_line.hpp"
#include "support/physics_util.hpp"
#include "support/run_outputs.hpp"
#include "support/scratch_directory.hpp"

namespace otm {
namespace {

namespace fs = std::filesystem;

using test::bytes_of;
using test::comparable_summary;
using test::expect_same_outputs;
using test::quiet;

struct Interruption {
  long step;
  int threads_before, threads_after;
};

// Runs the scene to the end, then once more interrupted after each given step and resumed;
// every resumed directory must equal the uninterrupted one.
void expect_resumes_identical(const Scene& scene, const std::vector<Interruption>& cuts) {
  const fs::path root = test::scratch_directory();
  const fs::path full = root / "uninterrupted";
  const RunResult done = run_scene(scene, quiet(full, 1));
  ASSERT_EQ(done.exit_code, kExitOk) << done.message;
  for (const Interruption& cut : cuts) {
    SCOPED_TRACE("interrupted after step " + std::to_string(cut.step) + " on " +
                 std::to_string(cut.threads_before) + " thread(s), resumed on " +
                 std::to_string(cut.threads_after));
    ASSERT_LT(cut.step, done.steps);
    const fs::path dir = root / ("cut_" + std::to_string(cut.step));
    RunOptions first = quiet(dir, cut.threads_before);
    first.interrupt_after_step = cut.step;
    const RunResult stopped = run_scene(scene, first);
    ASSERT_EQ(stopped.exit_code, kExitInterrupted) << stopped.message;
    EXPECT_EQ(stopped.status, "interrupted");
    EXPECT_EQ(stopped.steps, cut.step);
    EXPECT_EQ(nlohmann::json::parse(bytes_of(dir / "summary.json"))["status"], "interrupted");
    const RunResult resumed = resume_run(dir.string(), quiet(dir, cut.threads_after));
    ASSERT_EQ(resumed.exit_code, kExitOk) << resumed.message;
    EXPECT_EQ(resumed.steps, done.steps);
    expect_same_outputs(full, dir);
  }
  fs::remove_all(root);
}

// The first step of a run after which the condition holds (it sees the initial state too).
template <class Condition>
long first_step_where(const Scene& scene, Condition condition) {
  const fs::path dir = test::scratch_directory();
  long found = -1;
  RunOptions o = quiet(dir, 1);
  o.observer = [&](const Model& m) {
    if (condition(m) && found < 0 && m.state.step > 0) found = m.state.step;
  };
  run_scene(scene, o);
  fs::remove_all(dir);
  return found;
}

Scene terzaghi(std::vector<std::string> overrides) {
  for (const char* o : {"time.end=0.05", "time.critical_dt_every=40", "output.interval=0.004"})
    overrides.emplace_back(o);
  return load_scene(test::source_path("input/terzaghi.json"), overrides);
}

}  // namespace

// The implicit scheme: the resumed run finds its tangent patterns again where the uninterrupted
// one had kept them (schemes/implicit/newton.hpp), factorises the kept tangent's matrix from the
// checkpoint again, and the Newton totals, the step to try next and the energy accumulators (with
// the numerical dissipation of gamma = 0.6) come from the checkpoint.
TEST(Resume, ImplicitTerzaghi) {
  const Scene scene =
      load_scene(test::source_path("input/terzaghi.json"),
                 {"geometry.width=0.05", "time.end=1", "output.interval=0.1",
                  "solver.scheme=\"implicit\"", "time.dt=0.02", "solver.newmark_gamma=0.6"});
  expect_resumes_identical(scene, {{17, 1, 2}, {33, 2, 1}});
}

// The pressure projection's nodal and point parts (State::pressure_parts) are state: the
// Terzaghi column with the partial projection, explicit and implicit, interrupted and resumed.
TEST(Resume, TerzaghiWithThePressureProjection) {
  const std::vector<std::string> projection = {"solver.pressure_smoothing=projection",
                                               "solver.pressure_fluctuation_modulus=2"};
  expect_resumes_identical(terzaghi(projection), {{57, 1, 2}});
  std::vector<std::string> implicit = {"geometry.width=0.05", "time.end=1",
                                       "output.interval=0.1", "solver.scheme=\"implicit\"",
                                       "time.dt=0.02",        "solver.newmark_gamma=0.6"};
  implicit.insert(implicit.end(), projection.begin(), projection.end());
  expect_resumes_identical(load_scene(test::source_path("input/terzaghi.json"), implicit),
                           {{17, 2, 1}});
}

// The implicit scheme in plastic flow (the saturated Drucker-Prager footing at h = 0.25 m,
// 5 cm/s, dt = 0.1 s, to s/B = 0.19), cut at steps that solve with a factorisation kept from an
// earlier step, on 1 -> 2 and 2 -> 1 threads.
TEST(Resume, ImplicitPlasticFootingWithAKeptFactorisation) {
  const Scene scene =
      load_scene(test::source_path("input/footing_psi_20.json"),
                 {"geometry.spacing=0.25", "boundaries.footing.u_y.velocity=-0.05", "time.end=4",
                  "output.interval=0.5", "solver.scheme=\"implicit\"", "time.dt=0.1"});
  expect_resumes_identical(scene, {{14, 1, 2}, {33, 2, 1}});
}

// Before and after the re-estimate of the critical time step at step 40 (the estimate runs at
// the start of step 40, warm-started from the eigenvector of the one before), and at an
// arbitrary step, on 1 -> 2 and 2 -> 1 threads.
TEST(Resume, TerzaghiAroundATimeStepReestimate) {
  expect_resumes_identical(terzaghi({}), {{39, 1, 2}, {40, 2, 1}, {137, 1, 2}});
}

// Right after a rebuild of the neighbour bins and in the plastic flow under the footing edge
// (the drained Drucker-Prager footing at h = 0.2 m, to s/B = 0.2).
TEST(Resume, PlasticFootingAfterANeighbourRebuild) {
  const Scene scene = load_scene(test::source_path("input/footing_drained.json"),
                                 {"geometry.spacing=0.2", "time.end=4.25", "output.interval=0.5"});
  long rebuilds_at_start = -1;
  const long rebuilt = first_step_where(scene, [&](const Model& m) {
    if (rebuilds_at_start < 0) rebuilds_at_start = m.state.search.rebuilds();
    return m.state.search.rebuilds() > rebuilds_at_start;
  });
  const long plastic = first_step_where(scene, [](const Model& m) {
    long flowing = 0;
    for (std::size_t i = 0; i < m.state.points.count; ++i)
      flowing += m.state.points.plastic_strain[i] > 0.05;
    return flowing >= 20;
  });
  ASSERT_GT(rebuilt, 0) << "no neighbour rebuild in the run";
  ASSERT_GT(plastic, 0) << "no plastic zone in the run";
  expect_resumes_identical(scene, {{rebuilt, 1, 2}, {plastic, 2, 1}});
}

// Modified Cam-Clay's state (b^e, p'_c in Points::preconsolidation, the plastic shear strain):
// the undrained block of support/cam_clay_block.hpp (R0 = 1.5) cut in its plastic flow, with
// frames that hold p'_c.
TEST(Resume, CamClayBlockInPlasticFlow) {
  nlohmann::json j = test::cam_clay_block(1.5, 0.25, 0.08);
  j["output"] = {{"interval", 0.02}, {"vtu", true}};
  const Scene scene = test::scene_from(j, "cam_clay_block");
  const long plastic = first_step_where(scene, [](const Model& m) {
    const Points& p = m.state.points;
    for (std::size_t i = 0; i < p.count; ++i)
      if (p.preconsolidation[i] > 1.5e5 * (1.0 + 1e-3)) return true;
    return false;
  });
  ASSERT_GT(plastic, 0) << "no hardening in the run";
  expect_resumes_identical(scene, {{plastic + 10, 1, 2}});
}

// The dynamic stage of the coarse embankment: geostatic stage, then base shaking through
// dashpots and tied sides, with interpolating probes (their LME warm start is checkpointed).
TEST(Resume, EmbankmentInItsDynamicStage) {
  const Scene scene = load_scene(test::source_path("input/embankment.json"),
                                 {"geometry.spacing=1.0", "time.end=0.6", "output.interval=0.1"});
  expect_resumes_identical(scene, {{23, 2, 1}, {118, 1, 2}});
}

// A resumed run interrupted again, one step later and before its first probes row (probes every
// 7 steps), resumes once more to the uninterrupted result: the second checkpoint counts the
// probes.csv bytes the first resume kept.
TEST(Resume, InterruptedTwice) {
  const fs::path root = test::scratch_directory();
  const Scene scene = terzaghi({"output.probe_every=7"});
  ASSERT_EQ(run_scene(scene, quiet(root / "full", 1)).exit_code, kExitOk);
  RunOptions first = quiet(root / "cut", 1);
  first.interrupt_after_step = 50;
  ASSERT_EQ(run_scene(scene, first).exit_code, kExitInterrupted);
  RunOptions second = quiet(root / "cut", 2);
  second.interrupt_after_step = 51;
  ASSERT_EQ(resume_run((root / "cut").string(), second).exit_code, kExitInterrupted);
  ASSERT_EQ(resume_run((root / "cut").string(), quiet(root / "cut", 1)).exit_code, kExitOk);
  expect_same_outputs(root / "full", root / "cut");
  fs::remove_all(root);
}

// Periodic checkpoints (output.checkpoint_every) leave the results unchanged, and a resume
// from the last of them ends where the run ended.
TEST(Resume, PeriodicCheckpointsChangeNothing) {
  const fs::path root = test::scratch_directory();
  const RunResult plain = run_scene(terzaghi({}), quiet(root / "plain", 1));
  const RunResult with =
      run_scene(terzaghi({"output.checkpoint_every=100"}), quiet(root / "with", 2));
  ASSERT_EQ(plain.exit_code, kExitOk);
  ASSERT_EQ(with.exit_code, kExitOk);
  EXPECT_EQ(bytes_of(root / "plain" / "probes.csv"), bytes_of(root / "with" / "probes.csv"));
  ASSERT_TRUE(fs::exists(root / "with" / kCheckpointFile));
  const RunResult again = resume_run((root / "with").string(), quiet(root / "with", 1));
  EXPECT_EQ(again.exit_code, kExitOk);
  EXPECT_EQ(bytes_of(root / "plain" / "probes.csv"), bytes_of(root / "with" / "probes.csv"));
  fs::remove_all(root);
}

// A missing, truncated, corrupted or foreign checkpoint, or one whose input files changed, is
// refused as bad input (SceneError: exit 2), naming the file; the directory is left as it was.
TEST(Resume, RefusesDamagedCheckpoints) {
  const fs::path root = test::scratch_directory();
  const fs::path dir = root / "run";
  RunOptions o = quiet(dir, 1);
  o.interrupt_after_step = 30;
  ASSERT_EQ(run_scene(terzaghi({}), o).exit_code, kExitInterrupted);
  const fs::path checkpoint = dir / kCheckpointFile;
  const std::string good = bytes_of(checkpoint);
  const std::string probes = bytes_of(dir / "probes.csv");
  auto refused_with = [&](const std::string& bytes, const std::string& why) {
    std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << bytes;
    try {
      resume_run(dir.string(), quiet(dir, 1));
      ADD_FAILURE() << "accepted a checkpoint that is " << why;
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(checkpoint.string()), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
    }
    EXPECT_EQ(bytes_of(dir / "probes.csv"), probes) << "a refused resume touched probes.csv";
  };
  refused_with(good.substr(0, good.size() / 2), "truncated");
  std::string flipped = good;
  flipped[flipped.size() * 2 / 3] ^= 0x10;
  refused_with(flipped, "corrupted");
  refused_with("otmsoil is not this", "not an otmsoil checkpoint");
  refused_with("", "no checkpoint");
  std::ofstream(checkpoint, std::ios::binary | std::ios::trunc) << good;
  EXPECT_EQ(resume_run(dir.string(), quiet(dir, 1)).exit_code, kExitOk);
  fs::remove_all(root);
}

// A scene that reads a record file: changing the file after the checkpoint refuses the resume.
TEST(Resume, RefusesAChangedInputFile) {
  const fs::path root = test::scratch_directory();
  const fs::path record = root / "record.txt";
  std::ofstream(record) << "0 0\n1 1\n100 1\n";
  std::string text = bytes_of(test::source_path("input/terzaghi.json"));
  const std::string ramp = "{ \"type\": \"half_cosine\", \"duration\": 0.08 }";
  ASSERT_NE(text.find(ramp), std::string::npos);
  text.replace(text.find(ramp), ramp.size(), "{ \"type\": \"record\", \"file\": \"record.txt\" }");
  std::ofstream(root / "scene.json") << text;
  const Scene scene = load_scene((root / "scene.json").string(), {"time.end=0.05"});
  ASSERT_EQ(scene.input_files.size(), 1u);
  RunOptions o = quiet(root / "run", 1);
  o.interrupt_after_step = 10;
  ASSERT_EQ(run_scene(scene, o).exit_code, kExitInterrupted);
  std::ofstream(record) << "0 0\n1 2\n100 2\n";
  try {
    resume_run((root / "run").string(), quiet(root / "run", 1));
    ADD_FAILURE() << "resumed with a changed record file";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("has changed"), std::string::npos) << e.what();
  }
  fs::remove_all(root);
}

// The command line: SIGINT ends a run with exit 130 after the current step, a checkpoint and a
// summary with status "interrupted"; `otmsoil resume` finishes it with the probes of an
// uninterrupted run. SIGTERM gives 143. A SIGKILL leaves readable collections, no summary and a
// checkpoint to resume from.
TEST(Resume, SignalsFromTheCommandLine) {
  const fs::path root = test::scratch_directory();
  const std::string scene = test::source_path("input/terzaghi.json");
  const std::string common = "--threads 1 --set time.end=1.0 --set output.vtu=false";
  ASSERT_EQ(test::run_otmsoil("run " + scene + " --out " + (root / "full").string() + " " + common)
                .exit_code,
            0);
  for (const auto& [signal, code] : {std::pair{"INT", 130}, std::pair{"TERM", 143}}) {
    const fs::path dir = root / signal;
    // Started in the background; the signal comes once the first probes row is on disk.
    const std::string script = std::string(OTMSOIL_BINARY) + " run " + scene + " --out " +
                               dir.string() + " " + common + " 2>/dev/null & pid=$!; " +
                               "while [ ! -s " + (dir / "probes.csv").string() +
                               " ]; do sleep 0.05; done; sleep 0.3; kill -" + signal +
                               " $pid; wait $pid; echo \"exit=$?\"";
    const test::Outcome outcome = test::run_shell(script);
    EXPECT_NE(outcome.output.find("exit=" + std::to_string(code)), std::string::npos)
        << outcome.output;
    EXPECT_EQ(nlohmann::json::parse(bytes_of(dir / "summary.json"))["status"], "interrupted");
    EXPECT_TRUE(fs::exists(dir / kCheckpointFile));
  }
  const test::Outcome resumed =
      test::run_otmsoil("resume " + (root / "INT").string() + " --threads 2");
  EXPECT_EQ(resumed.exit_code, 0) << resumed.output;
  EXPECT_TRUE(bytes_of(root / "full" / "probes.csv") == bytes_of(root / "INT" / "probes.csv"));

  // SIGKILL in the middle of a run with periodic checkpoints (and frames): the collections are
  // complete files that list only frames on disk, summary.json is absent (the run never ended)
  // and the last complete checkpoint resumes to the uninterrupted result.
  const fs::path killed = root / "KILL";
  const std::string kill_script =
      std::string(OTMSOIL_BINARY) + " run " + scene + " --out " + killed.string() +
      " --threads 1 --set time.end=0.5 --set output.interval=0.02"
      " --set output.checkpoint_every=97 2>/dev/null & pid=$!; while [ ! -s " +
      (killed / kCheckpointFile).string() +
      " ]; do sleep 0.02; done; sleep 0.37; kill -KILL $pid;" + " wait $pid; echo \"exit=$?\"";
  EXPECT_NE(test::run_shell(kill_script).output.find("exit=137"), std::string::npos);
  EXPECT_FALSE(fs::exists(killed / "summary.json"));
  for (const char* collection : {"points.pvd", "nodes.pvd"}) {
    const std::string pvd = bytes_of(killed / collection);
    EXPECT_NE(pvd.find("</VTKFile>"), std::string::npos) << collection << " is incomplete";
    for (std::size_t at = pvd.find("file=\""); at != std::string::npos;
         at = pvd.find("file=\"", at + 1)) {
      const std::size_t begin = at + 6, end = pvd.find('"', begin);
      EXPECT_TRUE(fs::exists(killed / pvd.substr(begin, end - begin)))
          << collection << " lists a missing frame " << pvd.substr(begin, end - begin);
    }
  }
  const test::Outcome after_kill = test::run_otmsoil("resume " + killed.string());
  EXPECT_EQ(after_kill.exit_code, 0) << after_kill.output;
  const test::Outcome reference =
      test::run_otmsoil("run " + scene + " --out " + (root / "KILL_reference").string() +
                        " --threads 1 --set time.end=0.5 --set output.interval=0.02");
  ASSERT_EQ(reference.exit_code, 0);
  EXPECT_TRUE(bytes_of(root / "KILL_reference" / "probes.csv") == bytes_of(killed / "probes.csv"));
  EXPECT_EQ(comparable_summary(root / "KILL_reference"), comparable_summary(killed));
  const test::Outcome missing = test::run_otmsoil("resume " + (root / "nothing_here").string());
  EXPECT_EQ(missing.exit_code, 2) << missing.output;
  fs::remove_all(root);
}

}  // namespace otm
