// Explicit FDEM time integration: owns the state arrays (x, v, force slots, joint history,
// energy books), sequences the kernels of a step, the damped equilibrium phase and the
// energy audit. Kernels take the arrays they need; this class only orders them.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "common/error.hpp"
#include "fdem/crater.hpp"
#include "fdem/joint_kernel.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/model.hpp"
#include "fdem/time_step.hpp"

namespace H5 {
class Group;
}

namespace jetgroove::fdem {

struct SolverSettings {
  double safety_factor = 1.0;      // multiplies the stable-step estimate [-]
  int audit_interval = 100;        // steps between energy audits
  double audit_tolerance = 0.02;   // stop if |residual| > tol * energy scale [-]
  double mass_damping = 0.0;       // mass-proportional damping in the loading phase [1/s]
  double thermo_interval = 10.0;   // wall seconds between thermo lines [s]
  // Kernels over fewer items run serially: a fork/join costs more than a tiny loop, and on
  // a loaded machine far more. The result is the same either way (gather assembly). Tets and
  // joints count 1 each; nodes and faces, ~5x cheaper, count 1/4.
  int32_t parallel_min = 4096;
  // Non-finite guard: x and v are checked every this many steps (0 = off). The node kernels
  // test every x and v they write (inside the update, no pass of its own); 1 names the kernel
  // that produced the first non-finite value exactly, a longer interval names the first kernel
  // with a non-finite output at the step of detection (the value may have spread).
  int finite_check_interval = 1;
  // Fused tet + node kernel for tets whose nodes are theirs alone (tet_node_update): the same
  // result, less memory traffic. Off: separate tet and node kernels (the bench's A/B).
  bool fuse_tets_nodes = true;
  // Bound-based joint screen (fdem.joints.screen_interval): every this many steps (0 = off),
  // the intact joints whose strength utilisation is provably below 1 while no node moves
  // further than 2 N dt x the largest node speed skip the strength check (joint_screen_bound);
  // the screen is dropped early once the nodes have moved further. Bitwise the same results.
  int joint_screen_interval = 0;
  // Joints inside the fused tet + node sweep when every tet is fused (a fully fracturable
  // model): the joints whose tet A lies in a chunk of tets are computed just before the
  // chunk's update, while their nodes' data is in cache; the same result. Off: the joint
  // kernel runs on its own first. Off by default: idle A/B (bench row fdem_joint_sweep, 1e5
  // tets, session 5) 1.00-1.01x at 1 thread and 0.90-0.97x at 2 threads.
  bool fuse_joints = false;
};

// The non-finite guard found a NaN or Inf (message: step, kernel, index).
class NonFiniteError : public common::NumericsError {
public:
  using common::NumericsError::NumericsError;
};

// What the crater chain changed, refresh by refresh, so the wetted surface (which keeps only
// the result of its incremental updates) can be rebuilt exactly on restart. Entry e covers
// broken_ids[broken_off[e], broken_off[e+1]) and removed_ids[removed_off[e], ...).
struct CraterJournal {
  std::vector<uint8_t> broken, removed;         // [J], [T] what the entries cover so far
  std::vector<int32_t> broken_off{0}, broken_ids, removed_off{0}, removed_ids;
  std::vector<int32_t> aperture_entry;           // entries that recorded the openings
  std::vector<double> apertures;                 // [J per such entry] [m]
};

struct EquilibriumSettings {
  bool enabled = false;
  double damping = 0.0;         // mass-proportional damping c [1/s]; 0 = from the mesh
  double ke_tolerance = 1e-6;   // stop when KE < tol * (strain + joint elastic energy) [-]
  double max_time = 1e-3;       // [s] give up (NumericsError) after this damped time (> 0)
  double min_time = 0.0;        // [s] do not stop before
};

// One energy audit (all [J]). residual = external - (kinetic + elastic + joint_elastic +
// fracture + damping + removed); removed = energy taken out with removed fragments; relative = |residual| / largest energy scale seen so far.
struct EnergyAudit {
  double time = 0.0;  // [s]
  int64_t step = 0;
  double external = 0.0, kinetic = 0.0, elastic = 0.0, joint_elastic = 0.0;
  double fracture = 0.0, damping = 0.0, residual = 0.0, relative = 0.0;
  double removed = 0.0;  // kinetic + strain + joint elastic energy of removed fragments [J]
  double contact = 0.0;  // work against contact forces (stored + friction) [J]
  int32_t broken_joints = 0, softening_joints = 0;
};

// Wall time per kernel [s].
struct KernelTimes {
  double tets = 0, joints = 0, loads = 0, nodes = 0, audit = 0, output = 0, fracture = 0;
  double contact = 0;     // potential contact and bonded friction, with their power for the audit
  double tets_nodes = 0;  // the fused tet + node kernel (tet_node_update)
};

class Simulation {
public:
  Simulation(Model model, SolverSettings settings);

  // Switches the fracture-to-crater chain on (docs/fdem.md, Crater): the load named
  // water_load moves onto the wetted surface, fragments are refreshed and removed every
  // fs.removal_interval steps. Call before the first step.
  // contact: also contact between tets with free faces (fdem.contact.enabled).
  void enable_fracture(const FractureSettings& fs, const CraterSettings& cs,
                       const std::string& water_load = "jet", bool contact = false);
  // Sets the velocities [3N] [m/s] (initial conditions of impact tests); before the first step.
  // Their kinetic energy enters the audit's external term as the initial energy.
  void set_velocities(const std::vector<double>& v);
  // Pre-cut cracks (initial flaws): every point of the listed joints becomes Broken with no
  // energy dissipated (compression penalty only). The chain sees them at its next refresh.
  void precut_joints(const std::vector<int32_t>& joints);
  Crater* crater() { return crater_.get(); }  // null when the chain is off
  const Crater* crater() const { return crater_.get(); }

  // Damped phase under the loads' values just before t = 0 (confinement, gravity, Pb) until the
  // kinetic energy falls below the tolerance; velocities are then zeroed. Returns its steps.
  int64_t equilibrate(const EquilibriumSettings& eq);
  // Steps until time >= end_time; calls observer every observer_interval steps (0 = never).
  void run(double end_time, const std::function<void(const Simulation&)>& observer = {},
           int observer_interval = 0);
  void step();  // one explicit step (audits when the step count hits the interval)
  // Moves the clock forward to t [s] >= time() without stepping (fdem.time.fast_forward: the
  // state is held; the next crater refresh fills the cracks over the skipped time).
  void advance_clock(double t);
  EnergyAudit audit_now();  // full audit at the current state (between steps)

  const Model& model() const { return m_; }
  const TimeStepEstimate& time_step() const { return dt_; }
  double dt() const { return dt_.dt; }
  double time() const { return t_; }
  int64_t step_count() const { return step_; }
  const std::vector<double>& x() const { return x_; }  // [3N] [m]
  const std::vector<double>& v() const { return v_; }  // [3N] [m/s]
  const std::vector<JointPointState>& joint_state() const { return jstate_; }
  const std::vector<EnergyAudit>& audits() const { return audits_; }
  const KernelTimes& kernel_times() const { return times_; }
  // Tets whose forces and nodes go through the fused kernel (tet_node_update) [-].
  int32_t fused_tet_count() const { return static_cast<int32_t>(fused_tets_.size()); }
  // The last step computed its joints inside the tet + node sweep (SolverSettings::fuse_joints;
  // their time is then booked under tets_nodes, the cross-partition joints under joints).
  bool joints_in_sweep() const { return sweep_used_; }
  // Joint evaluations that skipped the strength check by the screen, summed over steps [-].
  int64_t screened_joint_evaluations() const { return screened_evaluations_; }
  std::string timing_table() const;
  std::string thermo_line() const;
  // Cauchy stress per tet, xx yy zz xy yz xz [Pa] (6T).
  std::vector<double> tet_stress() const;
  // Per-joint damage: mean softening progress D of its points [-] (J).
  std::vector<double> joint_damage() const;
  // Overrides the time step (tests of the stability guard); logs the ratio to the estimate.
  void set_dt(double dt);
  // Sets mass damping for the following steps [1/s].
  void set_mass_damping(double c) { mass_damping_ = c; }
  // Non-finite guard: true when every position and velocity is finite (O(N)).
  bool state_finite() const;
  // Checkpoints (definitions in fdem/checkpoint.cpp): the full state into g / back from g.
  // load_state needs a Simulation built from the same model and settings, with fracture
  // enabled the same way, before its first step; it replaces the equilibrium phase.
  void save_state(H5::Group& g) const;
  void load_state(const H5::Group& g);
  // Books wall time spent writing output (done outside the class) for the timing table [s].
  void add_output_time(double seconds) { times_.output += seconds; }

private:
  void compute_forces(bool energies, bool fused, bool compact, bool sweep);
  void prepare_sweep();
  void sweep_joints_tets_nodes(const NodeKernelView& nk, bool energies, double* max_speed);
  const uint8_t* update_screen(const JointKernelView& jk);
  void book_screen_motion();
  void refresh_crater();
  void update_nodes(bool audit_step, bool fused, bool sweep);
  TetKernelView tet_view(bool energies);
  void split_fused_tets();
  EnergyAudit make_audit(double ke_minus);
  void check_audit(const EnergyAudit& a) const;
  void count_joints(EnergyAudit& a) const;
  double default_equilibrium_damping() const;
  [[noreturn]] void throw_nonfinite() const;

  Model m_;
  SolverSettings s_;
  TimeStepEstimate dt_;
  double t_ = 0.0;
  int64_t step_ = 0;
  double mass_damping_ = 0.0;
  bool frozen_time_ = false;  // equilibrium phase: loads evaluated at t = 0
  std::vector<double> eta_;
  // state
  std::vector<double> x_, v_;                      // [3N]
  std::vector<double> f_tet_, f_joint_, f_face_;   // [12T], [18J], [9F]
  std::vector<JointPointState> jstate_;            // [3J]
  // [J] 1 = a point of the joint has D > 0 (JointKernelView::damaged), valid while step_ ==
  // jdamaged_step_; rebuilt from jstate_ otherwise (first step, checkpoint load, pre-cuts).
  std::vector<uint8_t> jdamaged_;
  int64_t jdamaged_step_ = -1;
  // Tets whose 4 nodes have no other tet go through the fused tet + node kernel (steps without
  // a crater refresh); the other tets and nodes through tet_forces and node_update.
  std::vector<int32_t> fused_tets_, other_tets_, other_nodes_;
  // Layout of the joint forces in f_joint_ this step (JointKernelView::compact): compact
  // except on crater refresh steps, whose removals zero slots in the Topology layout.
  bool compact_joints_ = false;
  std::vector<int32_t> joint_code_;  // NodeKernelView::joint_code [joint_inc slots]
  std::vector<int32_t> tet_prefetch_;  // NodeKernelView::tet_prefetch [4T]
  std::vector<uint64_t> tet_joint_code_;  // NodeKernelView::tet_joint_code [T]
  // Joints in the sweep (SolverSettings::fuse_joints): possible when every tet is fused and
  // the joints are sorted by tet A < tet B (Topology). Tets are split into sweep_parts_
  // contiguous parts (bounds sweep_bound_, multiples of kTetLanes), one per thread; each part
  // is swept in chunks, the joints whose tet A is in a chunk (from joint_start_ [T+1]) computed
  // just before its tets and nodes: their nodes are then not yet updated (tet B comes later).
  // Joints whose two tets lie in different parts (cross_, flags cross_flag_ [J]) are computed
  // before the sweep. Joints do not depend on when they are computed: the same result.
  bool sweep_ok_ = false, sweep_used_ = false;
  int sweep_parts_ = 0;
  std::vector<int32_t> joint_start_, sweep_bound_, cross_;
  std::vector<uint8_t> cross_flag_;
  JointKernelView jk_;  // the joint view of the step (compute_forces)
  // Joint screen (SolverSettings::joint_screen_interval): screened_[j] = 1 while joint j
  // provably passes its strength check, valid while no node has moved more than
  // screen_radius_ [m] since the screen at step screen_step_ (-1: none yet, or dropped by a
  // crater refresh, a pre-cut or a checkpoint load: the next step screens). screen_moved_ [m]
  // bounds every node's displacement since the screen, from the kernels' largest speed
  // last_max_speed_ [m/s] plus position_slack_ [m] (rounding of x += v dt) per step.
  std::vector<uint8_t> screened_;
  bool screen_valid_ = false;
  int64_t screen_step_ = -1;
  int32_t screen_count_ = 0;
  double screen_radius_ = 0.0, screen_moved_ = 0.0, last_max_speed_ = 0.0, position_slack_ = 0.0;
  int64_t screened_evaluations_ = 0;
  // energy books
  std::vector<double> w_ext_, w_damp_, dw_ext_, dw_damp_;  // [N]
  std::vector<double> visc_, e_tet_;               // [T]
  std::vector<double> diss_, e_joint_;             // [J]
  std::vector<double> scratch_;
  double energy_scale_ = 0.0;
  double initial_energy_ = 0.0;  // kinetic energy given by set_velocities [J]
  std::vector<EnergyAudit> audits_;
  KernelTimes times_;
  std::unique_ptr<Crater> crater_;
  CraterJournal journal_;
  int64_t last_finite_check_ = 0;  // step of the last passing non-finite check
  // 1 if the node kernels of the last step wrote a non-finite x or v (NodeKernelView::nonfinite).
  uint8_t nodes_nonfinite_ = 0;
  double wall_start_ = 0.0, last_thermo_ = 0.0;
};

// Mean downward displacement [m] of the reference surface nodes (z = 0) on the z axis
// (x = y = 0): the centre deflection of the half-space checks; NaN if no node lies there.
double axis_surface_deflection(const Simulation& sim);

}  // namespace jetgroove::fdem
