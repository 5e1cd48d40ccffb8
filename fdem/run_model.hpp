// Runs a built Model as the settings say (equilibrium, loading phase, outputs): the
// CLI-independent entry point that tests and the fdem stage share.
#pragma once
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "fdem/checkpoint.hpp"
#include "fdem/model.hpp"
#include "fdem/settings.hpp"
#include "fdem/simulation.hpp"

namespace jetgroove::fdem {

struct RunResult {
  EnergyAudit final_audit;
  double max_relative_residual = 0.0;  // over all audits [-]
  int64_t steps = 0, equilibrium_steps = 0;
  TimeStepEstimate time_step;
  std::vector<std::string> outputs;    // files written, relative to out_dir
  std::string timing_table;
  double wall_s = 0.0;                 // [s] this invocation
  double wall_earlier_s = 0.0;         // [s] earlier invocations of a resumed run, up to its checkpoint
  int64_t resumed_from_step = -1;      // step of the checkpoint resumed from (-1 = fresh run)
  std::filesystem::path last_checkpoint;  // newest checkpoint written (empty if none)
  double early_stop_time = -1.0;       // [s] when fdem.time.early_stop ended the run (-1 = ran to end_time)
  int64_t fast_forward_jumps = 0;      // fdem.time.fast_forward: jumps of the clock
  double fast_forward_skipped = 0.0;   // [s] simulated time they skipped
};

// Equilibrium phase (if enabled), loading phase to s.end_time (or until s.early_stop finds no
// new broken joint and no removal for its window), outputs in out_dir (skipped if
// out_dir is empty): <prefix>.pvd + frames, <prefix>_joints.pvd, energy.csv. The simulation
// is handed to `inspect` at the end (tests read the state there).
// ck: checkpoints during the loading phase and the resume policy (docs/reliability.md); a
// resumed run skips the equilibrium phase and continues frames, crater.csv and the audit. A
// NumericsError of the run names the newest (finite) checkpoint as the last good state.
RunResult run_model(const FdemSettings& s, Model model, const std::filesystem::path& out_dir,
                    const std::function<void(const Simulation&)>& inspect = {},
                    const CheckpointOptions& ck = {});

}  // namespace jetgroove::fdem
