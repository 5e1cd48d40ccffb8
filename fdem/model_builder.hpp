// Builds a Model from FdemSettings (mesh generation or reading, zones, homogeneous material,
// constraints, confinement, pressures, the jet) and runs it: the CLI-independent entry point
// that tests and the fdem stage share.
#pragma once
#include <filesystem>
#include <string>
#include <vector>

#include "fdem/loads.hpp"
#include "fdem/model.hpp"
#include "fdem/settings.hpp"
#include "fdem/simulation.hpp"

namespace jetgroove::fdem {

// Face ids of a named bounding-box plane set ("xmin" ... "zmax") of the reference mesh.
std::vector<int32_t> named_face_set(const Topology& topo, const std::string& name);

TetMesh make_mesh(const MeshSettings& s);
// jet: absolute pressure field for zmax when s.loads.jet (e.g. JetLoad::pressure_batch).
Model build_model(const FdemSettings& s, const TetMesh& mesh, const PressureField& jet = {});

struct RunResult {
  EnergyAudit final_audit;
  double max_relative_residual = 0.0;  // over all audits [-]
  int64_t steps = 0, equilibrium_steps = 0;
  TimeStepEstimate time_step;
  std::vector<std::string> outputs;    // files written, relative to out_dir
  std::string timing_table;
  double wall_s = 0.0;
};

// Equilibrium phase (if enabled), loading phase to s.end_time, outputs in out_dir (skipped if
// out_dir is empty): <prefix>.pvd + frames, <prefix>_joints.pvd, energy.csv. The simulation
// is handed to `inspect` at the end (tests read the state there).
RunResult run_model(const FdemSettings& s, Model model, const std::filesystem::path& out_dir,
                    const std::function<void(const Simulation&)>& inspect = {});

}  // namespace jetgroove::fdem
