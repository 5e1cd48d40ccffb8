// The `cfd:` block of a case file: declaration (cfd_schema) and its plain settings struct.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "common/config.hpp"

namespace jetgroove::cfd {

enum class CfdSource { OpenFoam, Import };

// Initial-residual targets of the SIMPLE loop (OpenFOAM's normalised residuals).
struct ResidualTargets {
  double p = 1e-4;           // pressure
  double u = 1e-3;           // in-plane velocity components Ux, Uy
  double turbulence = 1e-2;  // k, omega / epsilon
};

// Under-relaxation of the SIMPLE loop.
struct Relaxation {
  double p = 0.3, u = 0.7, turbulence = 0.7;
};

struct CfdSettings {
  CfdSource source = CfdSource::OpenFoam;
  std::filesystem::path import_file;   // source == Import: resolved against the case file
  std::vector<double> standoffs;       // [m] nozzle exit to target, strictly increasing
  std::string mesh_level = "medium";   // coarse | medium | fine (each 2x the previous)
  int coarse_cells_per_radius = 8;     // radial cells across the nozzle radius, coarse level
  double axial_aspect = 2.0;           // [-] axial / radial cell size in the bore and gap
  double radial_growth = 1.08;         // [-] cell growth ratio outward from the nozzle radius
  double tip_radius = 2.0;             // [d] radius of the flat nozzle tip, in nozzle diameters
  double outer_radius = 10.0;          // [d] far-field radius, in nozzle diameters
  double wedge_angle = 1.0;            // [deg] wedge opening angle
  std::string turbulence_model = "kOmegaSST";  // kOmegaSST | realizableKE
  double inlet_intensity = 0.05;       // [-] turbulence intensity at the bore inlet
  double ambient_intensity = 0.0005;   // [-] intensity of entrained far-field fluid (of v_ideal)
  int iterations = 3000;               // SIMPLE iteration limit
  int converged_window = 100;          // iterations in a row meeting the targets to stop
  int check_interval = 50;             // iterations between convergence checks and field writes
  // The iteration limit rounded up to a whole number of check intervals (the last is written).
  int iteration_limit() const { return (iterations + check_interval - 1) / check_interval * check_interval; }
  double stagnation_tolerance = 1e-3;  // [-] max change of the stagnation probe over the
                                       //     window, relative to dP/rho
  double force_tolerance = 1e-3;       // [-] max relative change (max - min) of the target
                                       //     force over the window
  bool require_convergence = true;     // non-convergence is an error (else a warning + flag)
  ResidualTargets residuals;
  Relaxation relaxation;
  double blowup_residual = 10.0;       // [-] an initial residual above this is divergence
  std::string openfoam_dir = "/usr/share/openfoam";  // WM_PROJECT_DIR of every process
  std::string openfoam_bin_dir = "/usr/bin";         // where blockMesh, simpleFoam, ... live

  // Radial cells across the nozzle radius at the chosen level (coarse x 1, 2, 4).
  int cells_per_radius() const;
};

// The `cfd` block: physics inputs (standoffs) have no default; numerical settings do.
common::KeySpec cfd_schema();

// Converts the validated block; cross-field problems (standoffs missing for openfoam,
// import_file missing for import, unsorted standoffs) are located ConfigErrors.
CfdSettings parse_cfd_settings(const common::ConfigView& cfd_block);

// Canonical text of the settings that determine the result (for the manifest and cache).
std::string settings_yaml(const CfdSettings& s);

}  // namespace jetgroove::cfd
