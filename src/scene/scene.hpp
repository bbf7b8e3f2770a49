// A validated scene: everything a run needs, in SI units, after defaults are applied.
// The JSON schema is documented key by key in input/README.md.
#pragma once

#include <array>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/lme_metric.hpp"
#include "physics/materials/drucker_prager.hpp"
#include "physics/permeability.hpp"
#include "physics/time_function.hpp"

namespace otm {

// `text` with every control character (bytes 0x00-0x1f and 0x7f) written as an escape:
// \n, \r, \t, else \xNN. Messages echo file names, key paths and record lines as given;
// escaped, a newline cannot split a message and a NUL cannot cut it short.
std::string escape_control_characters(const std::string& text);

// Values, file lines, override texts and key paths quoted in messages are cut to this many
// characters: `text` itself when short, else its beginning and "...".
inline constexpr std::size_t kMaxExcerpt = 80;
std::string excerpt(const std::string& text);

// Raised for any bad input; what() is the one-line message
// "<file>: <key>: <value> <what is allowed>" (control characters escaped). The CLI prints it
// and exits with code 2.
class SceneError : public std::runtime_error {
 public:
  explicit SceneError(const std::string& message)
      : std::runtime_error(escape_control_characters(message)) {}
};

// Coordinates and sizes of a body may reach this many node spacings from 0: positions then
// keep about 1e-7 h of precision (the shape functions fail near 1e15 spacings).
inline constexpr double kMaxSpacingsFromOrigin = 1e9;

struct GeometrySpec {
  enum class Type { rectangle, polygon, mesh_file, embankment };
  Type type = Type::rectangle;
  double width = 0.0, height = 0.0;             // rectangle [m]
  std::array<double, 2> origin{0.0, 0.0};       // rectangle lower-left corner [m]
  std::vector<std::array<double, 2>> vertices;  // polygon, counter-clockwise [m]
  std::vector<std::string> edge_names;          // polygon: name of edge i (vertex i -> i+1)
  std::string mesh_file;                        // Gmsh .msh (physical lines name boundaries)
  // polygon: pairs of edges meshed with matching nodes (Gmsh periodic meshing, the second
  // edge the translate of the first); the embankment sets {"left", "right"}.
  std::vector<std::array<std::string, 2>> periodic_edges;
  // embankment (input/README.md "geometry"): a trapezoidal dam on a foundation layer, axis at
  // x = 0, base at y = 0; the parser turns it into `vertices` and `edge_names` [m, slope -].
  double embankment_height = 0.0, crest_width = 0.0, slope = 0.0;
  double foundation_thickness = 0.0, foundation_margin = 0.0;
  double spacing = 0.0;  // nominal node spacing h [m]
};

struct SoilSpec {
  enum class Model {
    hencky,
    neo_hookean_compaction,
    hencky_cauchy,
    drucker_prager,
    modified_cam_clay
  };
  Model model = Model::hencky;
  // Modified Cam-Clay: the initial tangent's, p'_0 / kappa* - 2 G / 3 with p'_0 the mean of
  // initial.effective_stress (set by the reader; derive(), check and the wave speeds use it).
  double lame_lambda = 0.0;          // [Pa]
  double shear_modulus = 0.0;        // G [Pa]
  double solid_density = 0.0;        // rho_s [kg/m^3]
  double porosity = 0.0;             // initial porosity n0 [-]
  double grain_bulk_modulus = 1e34;  // K_s [Pa]; enters Q only (Biot coefficient 1)
  // Drucker-Prager only (reference §4.1); angles in rad after reading (degrees in the scene).
  double friction_angle = 0.0, dilatancy_angle = 0.0;  // phi, psi [rad]
  double cohesion = 0.0;                               // c0 [Pa]
  double hardening = 0.0;                              // H [Pa] (< 0: softening)
  double residual_cohesion = 0.0;                      // c_r [Pa], floor of softening
  ConeMatching cone = ConeMatching::plane_strain;
  // Modified Cam-Clay only (reference §7.3); shear_modulus is its constant G.
  double lambda_star = 0.0, kappa_star = 0.0;  // slopes of the NCL and a swelling line
  double critical_state_ratio = 0.0;           // M
  // The initial p'_c: uniform p'_c0 (soil.preconsolidation_pressure, or OCR times the p'_c of
  // the ellipse through a uniform initial.effective_stress), or with an OCR and the geostatic
  // stage each point's own, OCR (p' + q^2 / (M^2 p')) of its K0 stress (app/geostatic.cpp);
  // preconsolidation_pressure is then 0.
  double preconsolidation_pressure = 0.0;         // p'_c0 [Pa]
  std::optional<double> overconsolidation_ratio;  // OCR >= 1
  // p'_ref of the elastic law and the scale of its floors (step/model.cpp): p'_c0 if uniform,
  // else the largest initial p'_c of the body, that of the K0 stress at its base.
  double reference_pressure = 0.0;  // [Pa]
};

struct WaterSpec {
  double bulk_modulus = 0.0;  // K_w [Pa]
  double density = 1000.0;    // rho_w [kg/m^3]
  double permeability = 0.0;  // hydraulic conductivity k [m/s] (k0 at J = 1); drag = rho_w g / k
  PermeabilityLaw permeability_law;
};

// One degree of freedom of a boundary: free, fixed, or moved at a prescribed velocity.
struct ComponentBC {
  enum class Kind { free, fixed, velocity };
  Kind kind = Kind::free;
  double velocity = 0.0;  // [m/s], scaled by time_function
  TimeFunction time_function;
};

struct BoundarySpec {
  std::array<ComponentBC, 4> dof;       // indexed by otm::Dof: u_x, u_y, w_x, w_y
  std::optional<double> pore_pressure;  // prescribed p on a drained boundary [Pa]
  // Lysmer-Kuhlemeyer viscous dashpots on the mixture (u) equation: traction
  // -rho V_p (v.n) n - rho V_s (v.t) t, undrained V_p (input/README.md "boundaries").
  bool absorbing = false;
};

struct LoadSpec {
  std::string boundary;
  std::array<double, 2> traction{0.0, 0.0};  // total traction [Pa], scaled by time_function
  TimeFunction time_function;
};

struct BaseAccelerationSpec {
  double amplitude = 0.0;  // horizontal base acceleration a(t) = amplitude * f(t) [m/s^2]
  TimeFunction time_function;
};

// Steps a run may take to time.end: the time accumulates step by step, and far more steps
// stop advancing it in double precision (t + dt == t).
inline constexpr double kMaxSteps = 1e12;

struct TimeSpec {
  double end = 0.0;          // [s]
  double cfl = 0.5;          // dt = cfl * dt_critical
  std::optional<double> dt;  // fixed step [s], overrides cfl
  std::optional<long> max_steps;
  int critical_dt_every = 100;  // re-estimate dt_critical every this many steps
};

struct LmeSpec {
  double gamma = 1.8;       // beta = gamma / h^2
  double tolerance = 1e-6;  // support radius h sqrt(-ln(tol) / gamma)
  enum class Search { cell_list, kd_tree };
  Search search = Search::cell_list;
  double skin = 0.3;  // neighbour-bin skin as a fraction of the support radius
  // The prior's metric B (core/lme_metric.hpp, reference §6.5), h0 = geometry.spacing.
  LmeMetric metric = LmeMetric::elastic;
  double max_size_ratio = 1.25;  // c of the elastic metric's size bound
  double reuse = 0.0;  // LmeSettings::reuse_tolerance; 0: every point solved at every step
};

struct SolverSpec {
  // Drag evaluated at wdot_pred + drag_gamma dt wddot_{k+1} (reference §6.3):
  // explicit 0, trapezoidal (the seed's) 0.5, backward Euler 1.
  enum class Drag { explicit_, trapezoidal, backward_euler };
  Drag drag = Drag::trapezoidal;
  // Pore-pressure increment of phase 4 as computed at the points (none), projected onto the
  // nodes and interpolated back (nodal), or the pressure split into a nodal part and a point
  // part (projection: a lumped mixed pressure, docs/method.md "Pore-pressure stabilisation"),
  // against checkerboard pressures near the undrained limit (input/README.md, "solver").
  enum class PressureSmoothing { none, nodal, projection };
  PressureSmoothing pressure_smoothing = PressureSmoothing::none;
  // projection: the modulus M_f of the pressure's fluctuation about its nodal part, in units of
  // the shear modulus G; a point's share of the nodal part is alpha = Q / (Q + M_f), so 0 is
  // the full projection (alpha = 1).
  double pressure_fluctuation_modulus = 0.0;
  // Volume change of phase 3 as the points' gradients give it (none), or projected onto the
  // nodes and interpolated back, the point's F scaled to it (nodal: F-bar with a nodal
  // average; docs/decisions/0021), against volumetric locking at the undrained limit.
  enum class VolumeSmoothing { none, nodal };
  VolumeSmoothing volume_smoothing = VolumeSmoothing::none;
  // Point quadrature of the nodal forces as it is (point), or with the test-function gradients
  // corrected per node so that a uniform stress balances its traction exactly (consistent;
  // core/integration_correction.hpp, input/README.md "solver").
  enum class Integration { point, consistent };
  Integration integration = Integration::point;
  double energy_growth_limit = 10.0;  // stability guard factor, docs/method.md "Stability guard"
  double mass_damping = 0.0;          // alpha [1/s]: force -alpha M v (quasi-static phases)
  // Time integration: explicit central differences (the default) or the seed's implicit
  // Newmark with Newton (schemes/implicit/, docs/implicit.md; requires time.dt).
  enum class Scheme { explicit_, implicit };
  Scheme scheme = Scheme::explicit_;
  double newmark_gamma = 0.5, newmark_beta = 0.25;
  double newton_tolerance = 1e-8;             // on |R| relative to its force scale
  double newton_increment_tolerance = 1e-10;  // on |correction| relative to |increments|
  int newton_max_iterations = 25;
  // Newton keeps its factorised tangent while each iteration brings the residual norm down to at
  // most this fraction of the one before (0: a fresh tangent every iteration;
  // schemes/implicit/newton.hpp).
  double newton_reuse_ratio = 0.5;
  // A step whose Newton does not converge is retried with dt halved, down to this fraction of
  // time.dt; below it the run stops (exit 3).
  double dt_floor_fraction = 1.0 / 1024.0;
};

// Geostatic initial stage (reference §5, "Decision: the initial state").
struct GeostaticSpec {
  // How the K0 state is brought to equilibrium under gravity: damped explicit settling, or the
  // static drained solve with Newton in load steps (schemes/implicit/static_gravity.hpp).
  enum class Settling { damped, static_ };
  double water_table = 0.0;  // elevation y of the water table [m]
  std::optional<double> K0;  // lateral earth pressure coefficient; default from the soil
  Settling method = Settling::damped;
  int load_steps = 1;                // static: the out-of-balance force in this many steps
  double settling_damping = 0.0;     // alpha of the drained settling stage [1/s]
  double velocity_tolerance = 1e-3;  // settled when max |v| < this [m/s]
  std::optional<double> min_time;    // settle at least this long [s]; default in input/README.md
  double max_time = 0.0;             // give up settling after this long [s]
};

struct ProbeSpec {
  // How a probe at a point reads the model: at the nearest material point or node, or
  // interpolated at its position (app/probes.hpp).
  enum class Sample { nearest, interpolate };
  std::string name;
  std::string field;                    // see input/README.md for the list
  std::array<double, 2> point{0, 0};    // for point fields [m], initial configuration
  std::string boundary;                 // for field "reaction"
  Sample sample = Sample::interpolate;  // for point fields
};

struct OutputSpec {
  long every = 0;         // VTU frame every this many steps (0: use interval)
  double interval = 0.0;  // or every this many seconds of simulated time
  bool vtu = true;        // write points.pvd / nodes.pvd
  // The frames' compression (input/README.md "output"): LZ4 writes the main job's frames in
  // about 1/6 of zlib's time, for files 28% larger (docs/decisions/0019-frames-in-lz4.md).
  enum class Compression { zlib, lz4, none };
  Compression compression = Compression::lz4;
  std::vector<ProbeSpec> probes;
  long probe_every = 1;  // probes.csv row every this many steps
  // A checkpoint (checkpoint.bin, for `otmsoil resume`) every this many steps, or every this
  // many seconds of simulated time; neither (0): only when a run is interrupted.
  long checkpoint_every = 0;
  double checkpoint_interval = 0.0;  // [s]
};

struct Scene {
  std::string file;  // the scene's path, for messages
  std::string name;  // file stem, default output folder name
  // The scene after the --set overrides, as JSON text, and the files it reads (mesh and
  // record files, resolved against the scene's folder): what a checkpoint holds and checks.
  std::string resolved_json;
  std::vector<std::string> input_files;
  GeometrySpec geometry;
  SoilSpec soil;
  // false when the scene has no "water" block: a dry, single-phase run (no w unknowns, no
  // drag, pore pressure 0, mass = dry density (1 - n) rho_s); `water` then keeps its defaults.
  bool has_water = true;
  WaterSpec water;
  std::array<double, 2> gravity{0.0, 0.0};  // [m/s^2]
  std::optional<BaseAccelerationSpec> base_acceleration;
  double initial_pore_pressure = 0.0;  // p_w0 [Pa]
  // "initial": {"effective_stress": [sxx, syy, szz]}: a uniform initial effective Cauchy
  // stress sigma' (tension positive) [Pa], for state-based soil models; no shear component.
  std::optional<std::array<double, 3>> initial_effective_stress;
  std::optional<GeostaticSpec> geostatic;  // "initial_state": {"type": "geostatic", ...}
  std::map<std::string, BoundarySpec> boundaries;
  // Tied boundary pairs: each node of the first moves with the node of the second at the
  // same elevation, in all four dofs (a free-field column; input/README.md "tied").
  std::vector<std::array<std::string, 2>> tied;
  std::vector<LoadSpec> loads;
  TimeSpec time;
  LmeSpec lme;
  SolverSpec solver;
  OutputSpec output;
};

// Reads, overrides (--set "a.b.c=value", value parsed as JSON, else as a string) and
// validates a scene file. Throws SceneError naming file, key, value and allowed range.
Scene load_scene(const std::string& path, const std::vector<std::string>& overrides = {});

// Same, from JSON text (for tests); `path` is used in messages only.
Scene parse_scene(const std::string& text, const std::string& path,
                  const std::vector<std::string>& overrides = {});

}  // namespace otm
