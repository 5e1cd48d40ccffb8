// HDF5 checkpoints of the FDEM loading phase (docs/formats.md, "fdem checkpoint"): the full
// solver and crater state plus what the run driver needs to continue its outputs, written
// atomically every N steps or T wall seconds, the newest two kept, refused for another case.
#pragma once
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fdem/simulation.hpp"

namespace jetgroove::fdem {

// Version of the checkpoint layout written; files of versions kCheckpointOldestVersion to it
// are read, others refused (IoError). 2 added the contact state (/simulation/crater/contact);
// a version-1 file has none, which only a run with contact off accepts.
constexpr long long kCheckpointSchemaVersion = 2;
constexpr long long kCheckpointOldestVersion = 1;

struct CheckpointSettings {
  bool enabled = true;
  int64_t interval_steps = 0;    // steps between checkpoints (0 = by wall time only)
  double wall_interval = 600.0;  // [s] wall time between checkpoints (0 = by steps only)
};

// What a checkpoint belongs to: sha256 of the case's resolved `fdem` block and of the
// boundary table (empty when the case has no jet). A mismatch is refused (ConfigError).
struct CheckpointIdentity {
  std::string config_sha256, table_sha256;
};

// The run driver's side of a checkpoint (run_model.cpp): frames written so far and the
// crater.csv text, so outputs continue as if the run had not been interrupted.
// fdem.time.fast_forward's quiet test (fdem/run_model.cpp): what it last saw and since when.
struct FastForwardState {
  double quiet_since = 0.0;               // [s] time of the last change
  std::array<int64_t, 3> progress{-1, -1, -1};  // broken joints, removals, wetted faces then
  int64_t jumps = 0;
  double skipped = 0.0;                   // [s] simulated time jumped over
};

struct RunnerState {
  std::vector<double> frame_times;  // [s] simulated time of every frame written
  std::string crater_csv;           // crater.csv content so far
  int64_t equilibrium_steps = 0;
  FastForwardState fast_forward;
  double wall_s = 0.0;              // [s] wall time of the run's loading and equilibrium up to here, over all invocations
};

// Resume policy: Auto starts afresh (deleting them) when the checkpoints belong to another
// case; Required (--resume) refuses them with a ConfigError. Both start afresh when none exist.
enum class ResumeMode { Never, Auto, Required };

struct CheckpointOptions {
  std::filesystem::path dir;  // where checkpoint_<step>.h5 go; empty = no checkpoints
  CheckpointIdentity identity;
  CheckpointSettings settings;
  ResumeMode resume = ResumeMode::Never;
};

// Writes dir/checkpoint_<step>.h5 (temporary + rename), then deletes all but the newest two.
// Returns the file written.
std::filesystem::path write_checkpoint(const std::filesystem::path& dir, const CheckpointIdentity& id,
                                       const Simulation& sim, const RunnerState& runner);
// Checkpoint files in dir, newest (highest step) first.
std::vector<std::filesystem::path> list_checkpoints(const std::filesystem::path& dir);
// Checks file's schema version and identity (IoError for a corrupt or foreign-version file,
// ConfigError for another case), then restores sim (fresh, fracture enabled as in the run)
// and returns the runner state.
RunnerState read_checkpoint(const std::filesystem::path& file, const CheckpointIdentity& id,
                            Simulation& sim);

// Drives checkpoints during a run: when to write, and the resume at the start.
class Checkpointer {
public:
  explicit Checkpointer(CheckpointOptions o);
  bool active() const { return active_; }
  // Restores sim from the newest valid checkpoint as the policy says; nullopt = start afresh.
  std::optional<RunnerState> resume(Simulation& sim);
  // True when a checkpoint is due after this step (interval_steps or wall_interval); cheap.
  bool due(const Simulation& sim) const;
  // Writes a checkpoint now (no-op when inactive, already written at this step, or the
  // state is not finite).
  void write_now(const Simulation& sim, const RunnerState& runner);
  // Newest checkpoint written or resumed from (empty if none) and its step.
  const std::filesystem::path& last() const { return last_; }
  int64_t last_step() const { return last_step_; }

private:
  CheckpointOptions o_;
  bool active_ = false;
  double last_wall_ = 0.0;
  std::filesystem::path last_;
  int64_t last_step_ = -1;
};

// Dataset helpers shared by checkpoint.cpp and crater_state.cpp. Reads check the size
// (kAnySize = any) and throw IoError naming the file, the dataset and what was expected.
namespace ckpt {
constexpr size_t kAnySize = static_cast<size_t>(-1);
void write_i32(H5::Group& g, const std::string& name, const std::vector<int32_t>& v);
void write_u8(H5::Group& g, const std::string& name, const std::vector<uint8_t>& v);
void write_f64(H5::Group& g, const std::string& name, const std::vector<double>& v);
std::vector<int32_t> read_i32(const H5::Group& g, const std::string& name, size_t expected);
std::vector<uint8_t> read_u8(const H5::Group& g, const std::string& name, size_t expected);
std::vector<double> read_f64(const H5::Group& g, const std::string& name, size_t expected);
}  // namespace ckpt

}  // namespace jetgroove::fdem
