// Brazilian-disc virtual test through the FDEM solver: a jointed disc (homogeneous Macro or the
// granite microstructure) squeezed between two cushioned rigid platens moving at a set speed;
// force-displacement curve, indirect tensile strength 2P / (pi D t), first-crack location.
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "fdem/granite/brazilian_setup.hpp"
#include "fdem/granite/granite_settings.hpp"
#include "fdem/model.hpp"

namespace jetgroove::fdem {

// One disc test.
struct BrazilianRun {
  std::string label;                    // variant name (output sub-folder)
  BrazilianSpec spec;
  std::filesystem::path material_file;  // resolved material library
  MaterialLibrary library;              // its Macro row is the homogeneous disc (and the reference T)
  GraniteSettings granite;              // used when spec.microstructure (region: set from the disc)
};

// One cushioned jaw (side +1: top, pressing toward -y; -1: bottom). The cushion pressure is
// k x penetration, along the face normal. Flat: penetration side (y - (start - side u)), start
// = the platen plane at t = 0. Arc: a jaw of the disc radius centred at (0, -side u), covering
// |x| <= half_chord: penetration |p - centre| - start, start = the radius where contact begins.
struct Jaw {
  JawShape shape = JawShape::Flat;
  int side = 1;
  double start = 0.0;       // [m] platen plane (Flat) or contact radius (Arc) at t = 0
  double half_chord = 0.0;  // [m] half-width of the arc jaw (Arc only)
  double k = 0.0;           // cushion stiffness per area [Pa/m]
  // Penetration [m] (>= 0) of the point (x, y) [m] when the jaw has moved by u [m].
  double penetration(double x, double y, double u) const;
};

// Disc model with its two platen loads (named "platen_top", "platen_bottom"); the platens move
// by platen_displacement(spec, t) from their start planes.
struct DiscModel {
  Model model;
  double cushion = 0.0;        // platen cushion stiffness per area [Pa/m]
  double model_thickness = 0.0;  // meshed thickness (t or t / 2) [m]
  double force_scale = 1.0;      // modelled force x this = the whole disc's force [-]
  // Platen planes (Flat) or contact radii (Arc) at t = 0: the outermost rim quadrature point, so
  // contact starts at once (before contact the energies are round-off and the audit's relative
  // residual meaningless) [m].
  double platen_start_top = 0.0, platen_start_bottom = 0.0;
  Jaw top, bottom;               // the two jaws (start as above)
  double reference_force = 0.0;  // P_ref = pi D t T / 2, the force the cushion is made for [N]
  std::string granite_summary;   // realised microstructure (empty for Macro)
};
DiscModel build_disc_model(const BrazilianRun& run);

// Force [N] that the cushion of stiffness k [Pa/m] puts on the listed boundary faces at
// positions x [3N] [m] when the platen face is at y_platen [m]; side +1 = top platen pressing
// toward -y, -1 = bottom. Positive = compressive. Same 3-point rule as the pressure loads.
double platen_force(const Topology& topo, const double* x, const std::vector<int32_t>& faces, double k,
                    double y_platen, int side);
// The same for any jaw that has moved by u [m] (positive toward the centre).
double platen_force(const Topology& topo, const double* x, const std::vector<int32_t>& faces, const Jaw& jaw,
                    double u);

struct FirstCrack {
  bool found = false;
  double time = 0.0;       // [s]
  double x = 0.0, y = 0.0; // mean reference position of the joints broken first [m]
  int32_t joints = 0;      // joints broken at that sample
  bool central = false;    // in_central_third(x, y, D)
  FailureMode mode = FailureMode::None;  // OR of the failure modes of those joints' points
};
const char* failure_mode_name(FailureMode m);  // "tensile", "shear", "mixed", "none"

// Joints with a point at least `status` (Broken: cracked; Softening: damage onset) at a
// sample -> their count and mean reference mid-face position.
FirstCrack locate_first_crack(const Topology& topo, const std::vector<JointPointState>& state, double time,
                              double diameter, JointStatus status = JointStatus::Broken);

struct BrazilianResult {
  double peak_force = 0.0;         // P [N] (whole disc)
  double strength = 0.0;           // sigma_t = 2 P / (pi D t) [Pa] (ISRM formula)
  double contact_angle = 0.0;      // loaded arc 2 alpha at the peak [rad] (contact_half_angle)
  double centre_factor = 1.0;      // centre_stress_factor at that arc [-]
  double corrected_strength = 0.0; // centre_factor x strength: the Hondros centre stress at the peak [Pa]
  double peak_displacement = 0.0;  // platen displacement at the peak [m]
  double reference_strength = 0.0; // the Macro joint T [Pa]
  FirstCrack first_crack;   // first sample with a broken joint
  FirstCrack first_damage;  // first sample with a softening (damaged) joint
  int32_t tets = 0, joints = 0, broken_joints = 0;
  double dt = 0.0;                 // [s]
  int64_t steps = 0;
  double cpu_s = 0.0;              // process CPU time (user + sys) of the run [s]
  std::string stop_reason;
  std::vector<double> time, displacement, force;  // curve samples: [s], platen displacement [m], P [N]
};

// Runs one test; with a non-empty out_dir writes force_displacement.csv/.png,
// crack_pattern.png, brazilian.yaml and disc.pvd frames (start, first crack, end) there.
BrazilianResult run_brazilian(const BrazilianRun& run, const std::filesystem::path& out_dir);

// The Brazilian case file (root key `brazilian`): test keys, material_file, optional
// microstructure {seed, defect_intensity, defect_seed, minerals} and optional study {seeds,
// defect_intensities, mesh_sizes, rate_check}. Returns the variants of the study.
common::KeySpec brazilian_file_schema();
std::vector<BrazilianRun> load_brazilian_study(const std::filesystem::path& file);

// `jetgroove fdem brazilian FILE`: runs every variant into runs_dir/brazilian/<file stem>/<label>
// and writes study.csv, study.md and curves.png there. Returns the exit code.
int brazilian_command(const std::filesystem::path& file, const std::filesystem::path& runs_dir);

}  // namespace jetgroove::fdem
