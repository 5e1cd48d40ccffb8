// The coupling stage: runs/<case>/cfd/pressure_profiles.h5 -> fits, standoff decay, time/path
// -> runs/<case>/coupling/{boundary_table.h5, manifest.yaml, fits.csv, maps/, plots/}.
#pragma once
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "cfd/profiles/pressure_profiles.hpp"
#include "common/stage.hpp"
#include "coupling/coupling_settings.hpp"
#include "coupling/jet_model.hpp"
#include "coupling/pressure_map.hpp"

namespace jetgroove::coupling {

struct StandoffResult {
  IncrementProfile profile;           // the CFD profile as an increment above Pb
  ShapeFit fit;                       // the selected shape
  FitQuality quality;                 // of the selected shape
  std::vector<ShapeFit> all_fits;     // every registered shape (for the report)
  std::vector<FitQuality> all_quality;
  double table_force_error = 0;       // [-] force of the table row at this standoff / data - 1
};

struct CouplingResult {
  std::vector<StandoffResult> standoffs;  // increasing standoff
  JetModel model;
  BoundaryTable table;
  std::vector<PressureMap> maps;          // times x depths, time-major
};

// Converts a CFD profile to an increment profile (p - Pb).
IncrementProfile increment_profile(const cfd::Profile& p, double back_pressure);

// The whole computation, without files.
CouplingResult compute_coupling(const cfd::ProfileSet& profiles, const CouplingSettings& s);

// Writes boundary_table.h5, fits.csv, maps/*.vti and (if s.plots) plots/*.png into out_dir;
// returns output name -> path relative to out_dir. Plots are diagnostics: if plotting fails
// (no python3 with matplotlib) the stage warns, leaves them out and says why in
// notes["plots"] instead of failing.
std::map<std::string, std::string> write_coupling_outputs(
    const CouplingResult& result, const CouplingSettings& s, const std::filesystem::path& out_dir,
    std::map<std::string, std::string>* notes = nullptr);

// common::base_versions() plus VTK and Eigen: recorded in manifests and golden sets.
std::map<std::string, std::string> coupling_versions();

// Stage entry point used by the runner. Always does the work (skipping unchanged inputs is the
// runner's input-hash cache). Throws ConfigError / IoError / NumericsError.
void run_stage(const common::StageContext& ctx);

}  // namespace jetgroove::coupling
