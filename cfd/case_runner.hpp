// Runs one generated OpenFOAM case (blockMesh, extrudeMesh, checkMesh, simpleFoam) as
// subprocesses, watches the solver log, stops it once converged, and extracts the result.
#pragma once
#include <filesystem>
#include <functional>
#include <map>
#include <string>

#include "cfd/cfd_settings.hpp"
#include "cfd/openfoam_case.hpp"
#include "cfd/profiles/pressure_profiles.hpp"
#include "cfd/residual_log.hpp"

namespace jetgroove::cfd {

// Live state of one case for progress display (copied out under the caller's lock).
struct CaseProgress {
  std::string phase;      // "blockMesh", ..., "simpleFoam", "done"
  int iteration = 0;      // last SIMPLE iteration seen
  std::string residuals;  // "p 2.1e-05 Ux 1.4e-05 ..."
};
using CaseProgressFn = std::function<void(const CaseProgress&)>;

struct CaseResult {
  Profile profile;                             // standoff, r, p, provenance, exit flow
  ResidualLog residuals;                       // full residual history of simpleFoam
  std::map<std::string, double> program_wall_s;  // [s] per OpenFOAM program
  std::map<std::string, double> program_cpu_s;   // [s] user + system CPU per program
  int iterations = 0;                          // SIMPLE iterations run (the converged one if converged)
  double patch_force = 0;  // [N] sum of (p - Pb) A over the target faces (exact areas), full 2 pi
  std::string stop_reason;                     // "converged", "iteration limit"
};

// Runs the case in case_dir (written by write_case). Throws ExternalToolError, with the
// log file name and an excerpt, for a missing OpenFOAM, a program failure, a failed mesh
// check, divergence, and (if s.require_convergence) non-convergence.
CaseResult run_case(const std::filesystem::path& case_dir, const common::NozzleSetting& nozzle, const CfdSettings& s,
                    const MeshPlan& plan, const CaseProgressFn& progress = {});

// The solver step of run_case alone: runs simpleFoam in a meshed case and watches it; a
// converged run ends at the first convergence check (every s.check_interval iterations) that
// meets the targets, later output removed, whatever the solver had run past by then.
void run_solver(const std::filesystem::path& case_dir, const common::NozzleSetting& nozzle, const CfdSettings& s,
                const CaseProgressFn& progress, CaseResult& out);

// Extraction only (the case has run): profile and exit flow from postProcessing/.
Profile extract_case(const std::filesystem::path& case_dir, const common::NozzleSetting& nozzle, const MeshPlan& plan);

// "OpenFOAM-v1912" style version from a program log header ("Build  : OPENFOAM=1912 ...").
std::string openfoam_version_from_log(const std::filesystem::path& log);

}  // namespace jetgroove::cfd
