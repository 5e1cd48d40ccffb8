// The `fdem:` case block: its key declarations (fdem_schema) and the plain settings struct a
// validated block converts into (parse_fdem_settings). Units SI, as declared per key.
#pragma once
#include <array>
#include <filesystem>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/config.hpp"
#include "fdem/checkpoint.hpp"
#include "fdem/fracture/crater_metrics.hpp"
#include "fdem/fracture/fracture_settings.hpp"
#include "fdem/granite/granite_settings.hpp"
#include "fdem/mesh.hpp"
#include "fdem/simulation.hpp"

namespace jetgroove::fdem {

enum class MeshSource { Box, Disc, File };

// Face sets are named by the planes of the mesh bounding box.
inline const std::vector<std::string>& face_set_names() {
  static const std::vector<std::string> n{"xmin", "xmax", "ymin", "ymax", "zmin", "zmax"};
  return n;
}

struct MeshSettings {
  MeshSource source = MeshSource::Box;
  BoxMeshSpec box;          // source Box
  DiscMeshSpec disc;        // source Disc
  std::filesystem::path file;  // source File
  double min_quality = 0.05;   // reject tets below this shape quality [-]
  bool has_fracturable_box = false;
  Box3 fracturable;         // tets with centroid inside are fracturable, others continuum [m]
  // fdem.mesh.surround (issue 9 point 5): false = `continuum` (tets outside the fracturable
  // box share nodes), true = `jointed` (discrete with joints too strong to ever break).
  bool jointed_surround = false;
};

struct MaterialSettings {
  double density = 0.0;        // [kg/m3]
  double youngs_modulus = 0.0; // [Pa]
  double poisson_ratio = 0.0;  // [-]
  double damping_ratio = 0.0;  // Munjiza viscous damping, fraction of 2 h sqrt(E rho) [-]
};

struct JointSettings {
  double tensile_strength = 0.0;  // [Pa]
  double cohesion = 0.0;          // [Pa]
  double tan_phi = 0.0;           // [-]
  double g_ic = 0.0, g_iic = 0.0; // [N/m]
  double normal_penalty_factor = 10.0;      // p_n / E [-]
  double tangential_penalty_factor = 10.0;  // p_t / E [-]
};

struct Constraint {
  std::string faces;      // face set name
  std::string components; // subset of "xyz"
};

struct PressureSettings {
  std::string faces;            // face set name
  double pressure = 0.0;        // [Pa], compressive positive
  std::vector<double> times;    // [s] time function abscissae (empty: constant)
  std::vector<double> factors;  // [-]
};

struct LoadSettings {
  std::array<double, 3> gravity{0.0, 0.0, -9.81};  // [m/s2]
  std::vector<Constraint> constraints;
  bool has_confinement = false;
  std::array<double, 3> confinement{0, 0, 0};  // sigma_x, sigma_y, sigma_z [Pa], compression +
  bool jet = false;             // Pb + jet increment from the boundary table on zmax
  std::vector<PressureSettings> pressures;
  std::vector<std::string> absorbing;  // face sets with the viscous absorbing boundary
};

// Which arrays the .vtu frames carry (output cost is paid only for what a study looks at).
struct OutputSelection {
  std::vector<std::string> tet_fields;  // names from tet_output_fields(); empty = all
  bool joints = true;                   // write the joint surface series
  bool wants(std::string_view field) const;
};

// Every tet array the .vtu frames can carry, in file order.
std::span<const std::string_view> tet_output_fields();

struct OutputSettings {
  double vtu_interval = 0.0;    // [s] between .vtu frames (0 = first and last only)
  std::string prefix = "fdem";
  double crater_interval = 0.0;  // [s] between crater.csv rows (0 = at every removal)
  OutputSelection selection;
};

// fdem.time.early_stop (issue 9 point 5): the loading phase ends once neither a joint broke nor
// a fragment was removed for `window` of simulated time (checked from min_time on).
struct EarlyStopSettings {
  bool enabled = false;
  double window = 5e-6;   // [s] simulated time without a new broken joint or removal
  double min_time = 0.0;  // [s] never stop before (e.g. the end of the jet's rise)
};

// fdem.time.fast_forward: while the loads are steady and the rock has been quiet for `window`
// of simulated time (no new broken joint, removal or wetted face), the clock jumps to the
// moment the next filling crack is full (docs/fdem.md, "Fast forward"): a quiet rock under
// steady loads does nothing until the water arrives.
struct FastForwardSettings {
  bool enabled = false;
  double window = 5e-6;    // [s] quiet simulated time before a jump
  double min_jump = 1e-6;  // [s] jump only when the next wetting is at least this far off
};

struct FdemSettings {
  MeshSettings mesh;
  MaterialSettings material;
  bool jointed = true;  // false: no joints anywhere (pure continuum)
  JointSettings joints;
  double end_time = 0.0;  // [s] simulated time of the loading phase
  EarlyStopSettings early_stop;  // fdem.time.early_stop: end before end_time once converged
  FastForwardSettings fast_forward;  // fdem.time.fast_forward: skip quiet waits for the water
  // The jet load is steady (time-independent) from this time on, until load_steady_until [s]:
  // set by the stage from the boundary table's time history and path (a moving jet: never).
  double load_steady_from = 0.0;
  double load_steady_until = std::numeric_limits<double>::infinity();
  // fdem.time.mass_scaling: densities multiplied by this for inertia (>= 1, 1 = physical);
  // the stable step grows by its square root, wave speeds fall by it (issue 9 table e).
  double mass_scaling = 1.0;  // [-]
  SolverSettings solver;
  EquilibriumSettings equilibrium;
  LoadSettings loads;
  OutputSettings output;
  // Fracture-to-crater chain (`fdem.fracture`, docs/fdem.md "Crater"); off when absent.
  bool fracture_enabled = false;
  FractureSettings fracture;
  bool contact = false;  // fdem.contact.enabled: contact between tets with free faces
  CheckpointSettings checkpoint;  // fdem.checkpoint (docs/reliability.md)
  // Jet path and profile for the crater metrics: the stage sets the path from the boundary
  // table's jet axis; surface_z and an empty profile range are taken from the mesh.
  CraterSettings crater;
  // Granite microstructure (`fdem.granite`, docs/fdem.md "Granite"); homogeneous when absent.
  // fdem.material / fdem.joints stay the Macro block and must equal the library's Macro row.
  bool granite_enabled = false;
  GraniteSettings granite;
};

common::KeySpec fdem_schema();
// Converts a validated `fdem` block; cross-field problems throw a located ConfigError.
FdemSettings parse_fdem_settings(const common::ConfigView& fdem);

}  // namespace jetgroove::fdem
