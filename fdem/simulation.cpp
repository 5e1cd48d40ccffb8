// Explicit FDEM time integration and energy audit (see simulation.hpp).
#include "fdem/simulation.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iterator>
#include <limits>

#include "common/error.hpp"
#include "common/log.hpp"
#include "common/progress.hpp"
#include "fdem/joint_kernel.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/tet_kernel.hpp"

namespace jetgroove::fdem {

using common::cat;

namespace {
// Load clock of the equilibrium phase: just before t = 0, so loads take their initial values
// (a jet that starts at t = 0 contributes Pb only, not a water-hammer spike).
constexpr double kEquilibriumClock = -std::numeric_limits<double>::min();
}  // namespace

Simulation::Simulation(Model model, SolverSettings settings)
    : m_(std::move(model)), s_(settings) {
  if (m_.geom.volume.empty()) finish_model(m_);
  dt_ = estimate_time_step(m_, s_.safety_factor);
  common::log_info("fdem") << "time step: " << dt_.describe();
  mass_damping_ = s_.mass_damping;
  eta_ = viscous_coefficients(m_);
  const size_t nn = m_.topo.n_nodes, nt = m_.topo.tet_count(), nj = m_.topo.joint_count();
  x_ = m_.topo.x0;
  v_.assign(3 * nn, 0.0);
  f_tet_.assign(12 * nt, 0.0);
  f_joint_.assign(18 * nj, 0.0);
  f_face_.assign(9 * static_cast<size_t>(m_.topo.face_count()), 0.0);
  jstate_.assign(kJointPoints * nj, kIntactJointPoint);
  jdamaged_.assign(nj, 0);
  w_ext_.assign(nn, 0.0);
  w_damp_.assign(nn, 0.0);
  dw_ext_.assign(nn, 0.0);
  dw_damp_.assign(nn, 0.0);
  visc_.assign(nt, 0.0);
  e_tet_.assign(nt, 0.0);
  diss_.assign(nj, 0.0);
  e_joint_.assign(nj, 0.0);
  split_fused_tets();
  joint_code_ = make_joint_codes(m_.topo);
  tet_prefetch_ = make_tet_joint_prefetch(m_.topo);
  tet_joint_code_ = make_tet_joint_codes(m_.topo, tet_prefetch_);
  prepare_sweep();
  if (s_.joint_screen_interval > 0) {
    screened_.assign(nj, 0);
    double extent = 0.0;  // x += v dt rounds by at most half an ulp of |x| per component
    for (double c : m_.topo.x0) extent = std::max(extent, std::abs(c));
    position_slack_ = 4.0 * std::sqrt(3.0) * std::numeric_limits<double>::epsilon() * (2.0 * extent + 1e-3);
  }
  wall_start_ = last_thermo_ = omp_get_wtime();
}

void Simulation::split_fused_tets() {
  const Topology& t = m_.topo;
  std::vector<uint8_t> fused_node(t.n_nodes, 0);
  for (int32_t e = 0; e < t.tet_count(); ++e) {
    bool own = s_.fuse_tets_nodes;
    for (int c = 0; c < 4; ++c) {
      const int32_t n = t.tet_nodes[4 * e + c];
      own = own && t.tet_inc.offset[n + 1] - t.tet_inc.offset[n] == 1;
    }
    (own ? fused_tets_ : other_tets_).push_back(e);
    if (own)
      for (int c = 0; c < 4; ++c) fused_node[t.tet_nodes[4 * e + c]] = 1;
  }
  for (int32_t n = 0; n < t.n_nodes; ++n)
    if (!fused_node[n]) other_nodes_.push_back(n);
}

// Checks that the joints can go into the sweep and builds the parts for the current thread
// count (again only if it changes: no allocation in the step loop otherwise).
void Simulation::prepare_sweep() {
  const Topology& t = m_.topo;
  const int32_t nt = t.tet_count(), nj = t.joint_count();
  if (joint_start_.empty()) {
    sweep_ok_ = s_.fuse_joints && nj > 0 && other_tets_.empty() && other_nodes_.empty();
    for (int32_t j = 0; sweep_ok_ && j < nj; ++j)
      sweep_ok_ = t.joint_tets[2 * j] < t.joint_tets[2 * j + 1] &&
                  (j == 0 || t.joint_tets[2 * j - 2] <= t.joint_tets[2 * j]);
    for (int32_t e = 0; sweep_ok_ && e < nt; ++e) sweep_ok_ = fused_tets_[e] == e;
    if (!sweep_ok_) return;
    joint_start_.assign(nt + 1, nj);
    for (int32_t j = nj - 1; j >= 0; --j) joint_start_[t.joint_tets[2 * j]] = j;
    for (int32_t e = nt - 1; e >= 0; --e) joint_start_[e] = std::min(joint_start_[e], joint_start_[e + 1]);
  }
  if (!sweep_ok_) return;
  const int parts = nt >= s_.parallel_min ? std::max(1, omp_get_max_threads()) : 1;
  if (parts == sweep_parts_) return;
  sweep_parts_ = parts;
  sweep_bound_.assign(parts + 1, nt);
  for (int p = 0; p < parts; ++p)
    sweep_bound_[p] = static_cast<int32_t>(static_cast<int64_t>(nt) * p / parts / kTetLanes * kTetLanes);
  const auto part_of = [&](int32_t e) {
    return static_cast<int>(std::upper_bound(sweep_bound_.begin(), sweep_bound_.end(), e) - sweep_bound_.begin()) - 1;
  };
  cross_.clear();
  cross_flag_.assign(nj, 0);
  for (int32_t j = 0; j < nj; ++j)
    if (part_of(t.joint_tets[2 * j]) != part_of(t.joint_tets[2 * j + 1])) {
      cross_.push_back(j);
      cross_flag_[j] = 1;
    }
}

void Simulation::set_velocities(const std::vector<double>& v) {
  if (v.size() != v_.size()) throw common::InternalError("Simulation::set_velocities: expected 3N values");
  v_ = v;
  initial_energy_ = kinetic_energy(m_.mass.data(), v_.data(), m_.topo.n_nodes, scratch_);
}

void Simulation::enable_fracture(const FractureSettings& fs, const CraterSettings& cs,
                                 const std::string& water_load, bool contact) {
  if (step_ != 0) throw common::InternalError("Simulation::enable_fracture after the first step");
  crater_ = std::make_unique<Crater>(m_, fs, cs, water_load, contact);
  if (contact) {
    // Contact stiffness per area is ~9.8 p_c / h for regular tets (docs/fdem.md, Contact
    // interaction): the joint-penalty term of the step with p -> 9.8 p_c.
    double young = 0.0, dt_c = std::numeric_limits<double>::infinity();
    for (const auto& l : m_.laws) young = std::max(young, l.young);
    const double pc = 9.8 * fs.normal_penalty_factor * young;
    for (int32_t t = 0; t < m_.topo.tet_count(); ++t)
      dt_c = std::min(dt_c, 0.1 * m_.geom.h[t] * std::sqrt(m_.laws[m_.tet_material[t]].rho / pc));
    dt_c *= s_.safety_factor;
    common::log_info("fdem") << "contact time step " << dt_c << " s"
                             << (dt_c < dt_.dt ? " limits the step" : " does not limit the step");
    dt_.dt = std::min(dt_.dt, dt_c);
  }
  // The water load left m_.loads: its face slots must not keep stale forces.
  std::fill(f_face_.begin(), f_face_.end(), 0.0);
}

void Simulation::precut_joints(const std::vector<int32_t>& joints) {
  for (int32_t j : joints) {
    if (j < 0 || j >= m_.topo.joint_count())
      throw common::InternalError(cat("Simulation::precut_joints: joint ", j, " out of range"));
    for (int g = 0; g < kJointPoints; ++g)
      jstate_[kJointPoints * j + g] = {1.0, 0.0, JointStatus::Broken, FailureMode::None};
  }
  jdamaged_step_ = -1;
  screen_step_ = -1;  // screen again at the next step
  screen_valid_ = false;
}

void Simulation::refresh_crater() {
  const double t0 = omp_get_wtime();
  crater_->refresh(m_, CraterSolverArrays{x_, v_, f_tet_, f_joint_, f_face_, e_tet_, e_joint_, jstate_});
  crater_->journal_refresh(journal_);  // what a restart replays (crater_state.cpp)
  screen_step_ = -1;  // the refresh edits the state: screen again at the next step
  screen_valid_ = false;
  times_.fracture += omp_get_wtime() - t0;
}

void Simulation::set_dt(double dt) {
  common::log_warn("fdem") << "time step overridden: " << dt << " s = " << dt / dt_.dt
                           << " x the estimate";
  dt_.dt = dt;
}

TetKernelView Simulation::tet_view(bool energies) {
  TetKernelView tk = model_tet_view(m_);
  tk.eta = eta_.empty() ? nullptr : eta_.data();
  tk.x = x_.data();
  tk.v = v_.data();
  tk.f_slot = f_tet_.data();
  tk.visc_work = visc_.data();
  tk.energy = energies ? e_tet_.data() : nullptr;
  tk.parallel_min = s_.parallel_min;
  tk.skip = crater_ ? crater_->tet_skip() : nullptr;
  return tk;
}

// fused: the tets of fused_tets_ are left to update_nodes (tet_node_update); compact: the
// joint force layout (compact_joints_).
void Simulation::compute_forces(bool energies, bool fused, bool compact, bool sweep) {
  compact_joints_ = compact;
  double t0 = omp_get_wtime();
  TetKernelView tk = tet_view(energies);
  if (fused) {
    tk.n_tets = static_cast<int32_t>(other_tets_.size());
    tk.list = other_tets_.data();
  }
  if (tk.n_tets > 0) tet_forces(tk, dt_.dt);
  double t1 = omp_get_wtime();
  times_.tets += t1 - t0;
  if (m_.topo.joint_count() > 0) {
    JointKernelView jk;
    jk.n_joints = m_.topo.joint_count();
    jk.joint_nodes = m_.topo.joint_nodes.data();
    jk.h = m_.joint_h.data();
    jk.prop = m_.joint_prop.data();
    jk.props = m_.joint_props.data();
    jk.x = x_.data();
    jk.state = jstate_.data();
    jk.f_slot = f_joint_.data();
    jk.compact = compact;
    jk.dissipated = diss_.data();
    jk.energy = energies ? e_joint_.data() : nullptr;
    jk.parallel_min = s_.parallel_min;
    jk.skip = crater_ ? crater_->joint_skip() : nullptr;
    if (jdamaged_step_ != step_) mark_damaged_joints(jstate_.data(), jk.n_joints, jdamaged_.data());
    jk.damaged = jdamaged_.data();
    jk.screened = update_screen(jk);
    jk_ = jk;
    if (sweep)  // the rest go into the sweep (sweep_joints_tets_nodes)
      joint_forces_list(jk, cross_.data(), static_cast<int32_t>(cross_.size()));
    else
      joint_forces_all(jk);
    jdamaged_step_ = step_ + 1;  // the step this call belongs to ends with ++step_
  }
  double t2 = omp_get_wtime();
  times_.joints += t2 - t1;
  const double t_load = frozen_time_ ? kEquilibriumClock : t_;
  // Faces parallel from parallel_min / 4 per load (a box face set of the 1e5 block has ~1800):
  // measured ~40 ns per face, as much as a joint, so 4 x parallel_min left them serial.
  if (!m_.absorbing.empty()) zero_faces(m_.absorbing.faces, f_face_.data());
  pressure_forces(m_.topo, x_.data(), t_load, m_.loads, f_face_.data(),
                  std::max<int64_t>(1, s_.parallel_min / 4));
  // The dashpots at the velocities of the half step before (the explicit scheme's).
  if (!m_.absorbing.empty())
    absorbing_forces(m_.topo, x_.data(), v_.data(), m_.absorbing, f_face_.data(), std::max<int64_t>(1, s_.parallel_min / 4));
  if (crater_) crater_->pressure_forces(x_.data(), t_load);
  const double t3 = omp_get_wtime();
  times_.loads += t3 - t2;
  if (crater_ && crater_->contact()) {
    crater_->contact_forces(x_, v_, dt_.dt);
    times_.contact += omp_get_wtime() - t3;
  }
}

// Screens the joints every joint_screen_interval steps (and after anything that dropped the
// screen); returns the flags for this step's joint kernel, null when off or dropped.
const uint8_t* Simulation::update_screen(const JointKernelView& jk) {
  const int64_t n = s_.joint_screen_interval;
  if (n <= 0) return nullptr;
  if (screen_step_ < 0 || step_ >= screen_step_ + n || step_ < screen_step_) {
    double vmax2 = 0.0;
    for (int32_t i = 0; i < m_.topo.n_nodes; ++i) {
      const double* vi = &v_[3 * static_cast<size_t>(i)];
      vmax2 = std::max(vmax2, vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]);
    }
    // Headroom 2 for the speeds growing within the window (and for the rounding slack, so a
    // model at rest keeps its screen); exceeding it drops the screen.
    screen_radius_ = 2.0 * static_cast<double>(n) *
                     (dt_.dt * std::max(std::sqrt(vmax2), last_max_speed_) + position_slack_);
    screen_count_ = screen_joints(jk, screen_radius_, screened_.data());
    screen_step_ = step_;
    screen_moved_ = 0.0;
    screen_valid_ = true;
  }
  if (!screen_valid_) return nullptr;
  screened_evaluations_ += screen_count_;
  return screened_.data();
}

// After the node update: every node moved by at most last_max_speed_ dt this step.
void Simulation::book_screen_motion() {
  if (s_.joint_screen_interval <= 0 || !screen_valid_) return;
  screen_moved_ += last_max_speed_ * dt_.dt * (1.0 + 1e-12) + position_slack_;
  if (screen_moved_ > screen_radius_) screen_valid_ = false;  // until the next screen
}

// Each part of the tets on one thread, chunk by chunk: the chunk's joints (those whose tet A
// is in it, cross-part joints excepted), then its tets and nodes (tet_node_update_range).
void Simulation::sweep_joints_tets_nodes(const NodeKernelView& nk, bool energies, double* max_speed) {
  constexpr int32_t kChunk = 32 * kTetLanes;  // tets per chunk (~130 kB of data: stays in L2)
  const TetKernelView tk = tet_view(energies);
  const int32_t nt = static_cast<int32_t>(fused_tets_.size());
  const int parts = sweep_parts_;
  double vmax2 = 0.0;
  bool bad = false;
#pragma omp parallel num_threads(parts) reduction(max : vmax2) reduction(|| : bad) if (parts > 1)
  {
    const int nth = omp_get_num_threads();
    for (int p = omp_get_thread_num(); p < parts; p += nth)
      for (int32_t c0 = sweep_bound_[p]; c0 < sweep_bound_[p + 1]; c0 += kChunk) {
        const int32_t c1 = std::min(c0 + kChunk, sweep_bound_[p + 1]);
        joint_forces_range(jk_, joint_start_[c0], joint_start_[c1], cross_flag_.data());
        const NodeRangeResult r = tet_node_update_range(tk, fused_tets_.data(), nt, c0, c1, nk, dt_.dt);
        vmax2 = std::max(vmax2, r.max_speed2);
        bad = bad || r.nonfinite;
      }
  }
  if (max_speed) *max_speed = std::sqrt(vmax2);
  if (bad && nk.nonfinite) *nk.nonfinite = 1;
}

void Simulation::update_nodes(bool audit_step, bool fused, bool sweep) {
  const double t0 = omp_get_wtime();
  NodeKernelView nk = model_node_view(m_);
  nk.f_tet = f_tet_.data();
  nk.f_joint = m_.topo.joint_count() > 0 ? f_joint_.data() : nullptr;
  nk.joint_compact = compact_joints_;
  nk.joint_code = joint_code_.data();
  nk.tet_prefetch = compact_joints_ ? tet_prefetch_.data() : nullptr;
  nk.tet_joint_code = compact_joints_ ? tet_joint_code_.data() : nullptr;
  nk.f_face = f_face_.data();
  if (crater_) {
    nk.wet_inc = &crater_->incidence();
    nk.f_wet = crater_->slots();
    if (const ContactForces* cf = crater_->contact_forces_state()) {
      nk.c_off = cf->incidence_offset().data();
      nk.c_slot = cf->incidence_slot().data();
      nk.f_contact = cf->slots().data();
    }
  }
  nk.mass_damping = mass_damping_;
  nk.x = x_.data();
  nk.v = v_.data();
  nk.w_ext = w_ext_.data();
  nk.w_damp = w_damp_.data();
  nk.dw_ext = audit_step ? dw_ext_.data() : nullptr;
  nk.dw_damp = audit_step ? dw_damp_.data() : nullptr;
  nk.parallel_min = 4 * s_.parallel_min;
  nodes_nonfinite_ = 0;  // every node is written below: the kernels test what they write
  nk.nonfinite = &nodes_nonfinite_;
  double vmax[2] = {0.0, 0.0};  // largest node speed of each kernel [m/s]
  if (s_.joint_screen_interval > 0) nk.max_speed = &vmax[0];
  if (sweep) {
    sweep_joints_tets_nodes(nk, audit_step, nk.max_speed);
    times_.tets_nodes += omp_get_wtime() - t0;
  } else if (fused) {
    // Only this kernel's nodes and tets move: the others read no node of a fused tet.
    tet_node_update(tet_view(audit_step), fused_tets_.data(),
                    static_cast<int32_t>(fused_tets_.size()), nk, dt_.dt);
    const double t1 = omp_get_wtime();
    times_.tets_nodes += t1 - t0;
    nk.n_nodes = static_cast<int32_t>(other_nodes_.size());
    nk.list = other_nodes_.data();
    if (nk.max_speed) nk.max_speed = &vmax[1];
    if (nk.n_nodes > 0) node_update(nk, dt_.dt);
    times_.nodes += omp_get_wtime() - t1;
  } else {
    node_update(nk, dt_.dt);
    times_.nodes += omp_get_wtime() - t0;
  }
  last_max_speed_ = std::max(vmax[0], vmax[1]);
}

void Simulation::step() {
  const bool audit_step = s_.audit_interval > 0 && (step_ + 1) % s_.audit_interval == 0;
  const bool refresh = crater_ && crater_->due(step_);
  // A refresh needs every tet's forces and energies before it edits the state, so its
  // steps run the tet kernel on its own; other steps fuse tets and nodes where they can.
  const bool fused = !refresh && !fused_tets_.empty();
  // The joints inside the tet + node sweep: not on refresh steps (their forces must all be
  // there before the refresh); the parts follow the thread count.
  if (fused && sweep_ok_) prepare_sweep();
  const bool sweep = fused && sweep_ok_;
  sweep_used_ = sweep;
  compute_forces(audit_step || refresh, fused, !refresh, sweep);  // a removal books the stored energies
  if (refresh) refresh_crater();
  double ke_minus = 0.0;
  if (audit_step) ke_minus = kinetic_energy(m_.mass.data(), v_.data(), m_.topo.n_nodes, scratch_);
  update_nodes(audit_step, fused, sweep);
  book_screen_motion();
  if (crater_ && crater_->contact()) {
    const double t0 = omp_get_wtime();
    crater_->book_contact_work(v_, dt_.dt);
    times_.contact += omp_get_wtime() - t0;
  }
  ++step_;
  if (!frozen_time_) t_ += dt_.dt;
  if (s_.finite_check_interval > 0 && step_ % s_.finite_check_interval == 0) {
    // The node kernels tested every x and v they wrote, i.e. all of them (update_nodes): the
    // same answer as state_finite() without its pass over 6N doubles.
    if (nodes_nonfinite_) throw_nonfinite();
    last_finite_check_ = step_;
  }
  if (audit_step) {
    const double t0 = omp_get_wtime();
    audits_.push_back(make_audit(ke_minus));
    check_audit(audits_.back());
    times_.audit += omp_get_wtime() - t0;
  }
}

void Simulation::advance_clock(double t) {
  if (frozen_time_ || !(t >= t_))
    throw common::InternalError(cat("advance_clock: cannot move the clock from ", t_, " s to ", t, " s"));
  t_ = t;
}

// The audit sits at the integer step n whose forces were just computed: energies at x_n,
// kinetic energy as the mean of the half steps around n, works up to n (half of step n's
// increment), so the kinetic terms telescope exactly and the residual measures the
// quadrature of the internal work only.
EnergyAudit Simulation::make_audit(double ke_minus) {
  EnergyAudit a;
  a.time = t_ - (frozen_time_ ? 0.0 : 0.5 * dt_.dt);
  a.step = step_;
  const int64_t nn = m_.topo.n_nodes;
  const double ke_plus = kinetic_energy(m_.mass.data(), v_.data(), m_.topo.n_nodes, scratch_);
  a.kinetic = 0.5 * (ke_minus + ke_plus);
  a.external = initial_energy_ + sum_fixed_order(w_ext_.data(), nn, scratch_) -
               0.5 * sum_fixed_order(dw_ext_.data(), nn, scratch_);
  const double mdamp = sum_fixed_order(w_damp_.data(), nn, scratch_) -
                       0.5 * sum_fixed_order(dw_damp_.data(), nn, scratch_);
  a.damping = mdamp + sum_fixed_order(visc_.data(), m_.topo.tet_count(), scratch_);
  a.elastic = sum_fixed_order(e_tet_.data(), m_.topo.tet_count(), scratch_);
  a.joint_elastic = sum_fixed_order(e_joint_.data(), m_.topo.joint_count(), scratch_);
  a.fracture = sum_fixed_order(diss_.data(), m_.topo.joint_count(), scratch_);
  a.removed = crater_ ? crater_->removed_energy() : 0.0;
  a.contact = crater_ && crater_->contact() ? crater_->contact_work_at_audit() : 0.0;
  const double stored =
      a.kinetic + a.elastic + a.joint_elastic + a.fracture + a.damping + a.removed + a.contact;
  a.residual = a.external - stored;
  energy_scale_ = std::max({energy_scale_, std::abs(a.external), stored});
  a.relative = energy_scale_ > 0.0 ? std::abs(a.residual) / energy_scale_ : 0.0;
  count_joints(a);
  return a;
}

void Simulation::count_joints(EnergyAudit& a) const {
  int32_t broken = 0, soft = 0;
  for (int32_t j = 0; j < m_.topo.joint_count(); ++j) {
    int nb = 0, ns = 0;
    for (int g = 0; g < kJointPoints; ++g) {
      const JointStatus s = jstate_[kJointPoints * j + g].status;
      nb += s == JointStatus::Broken;
      ns += s == JointStatus::Softening;
    }
    broken += nb == kJointPoints;
    soft += (ns > 0 || nb > 0) && nb < kJointPoints;
  }
  a.broken_joints = broken;
  a.softening_joints = soft;
}

void Simulation::check_audit(const EnergyAudit& a) const {
  const double vals[] = {a.external, a.kinetic, a.elastic,  a.joint_elastic, a.fracture,
                         a.damping,  a.residual, a.removed, a.contact};
  const char* names[] = {"external work", "kinetic energy", "strain energy", "joint elastic energy",
                         "fracture energy", "damping energy", "residual", "removed energy", "contact work"};
  static_assert(std::size(vals) == std::size(names));
  for (size_t i = 0; i < std::size(vals); ++i)
    if (!std::isfinite(vals[i]))
      throw common::NumericsError(
          cat("fdem: energy audit at step ", a.step, ", t = ", a.time, " s: ", names[i],
              " is not finite; the run is unstable (", dt_.describe(),
              "); lower fdem.time.safety_factor"));
  if (a.relative > s_.audit_tolerance)
    throw common::NumericsError(
        cat("fdem: energy audit at step ", a.step, ", t = ", a.time, " s: residual ",
            a.residual, " J is ", 100.0 * a.relative, " % of the energy scale ", energy_scale_,
            " J, above the tolerance ", 100.0 * s_.audit_tolerance, " % (external ", a.external,
            ", kinetic ", a.kinetic, ", strain ", a.elastic, ", joint ", a.joint_elastic,
            ", fracture ", a.fracture, ", damping ", a.damping, ", removed ", a.removed, ", contact ",
            a.contact, " J; ",
            dt_.describe(),
            "); the time step is probably too large"));
}

namespace {
// Branch-free and vectorisable: a double is NaN or Inf exactly when its exponent bits are all set.
// Threaded over the same 4 x parallel_min threshold as the nodes: at 1e5 tets the check reads
// 19 MB, serial it was ~0.5 ms of a 8.5 ms 2-thread step (an OR, so any order gives the same).
bool all_finite(const std::vector<double>& a, int64_t pmin) {
  constexpr uint64_t kExponent = 0x7ff0000000000000ull;
  const int64_t n = static_cast<int64_t>(a.size());
  const double* p = a.data();
  uint64_t bad = 0;
#pragma omp parallel for simd schedule(static) reduction(| : bad) if (n >= pmin)
  for (int64_t i = 0; i < n; ++i) {
    uint64_t bits;
    std::memcpy(&bits, p + i, sizeof bits);
    bad |= static_cast<uint64_t>((bits & kExponent) == kExponent);
  }
  return bad == 0;
}
}  // namespace

bool Simulation::state_finite() const {
  const int64_t pmin = 3 * 4 * static_cast<int64_t>(s_.parallel_min);  // 3 values per node
  return all_finite(x_, pmin) && all_finite(v_, pmin);
}

namespace {
// Index of the first non-finite value in a[0, n), or -1.
int64_t first_nonfinite(const double* a, size_t n) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(a[i])) return static_cast<int64_t>(i);
  return -1;
}
}  // namespace

// Names the first kernel, in step order, whose output holds a non-finite value: its inputs
// (x, v of the step) were finite at the last check, so with a check every step it is the
// origin; with a longer interval the value may have spread from an earlier step.
void Simulation::throw_nonfinite() const {
  struct Where {
    const char* kernel;
    const char* item;
    const double* data;
    size_t n;
    int per;
  };
  std::vector<Where> w = {{"tets", "tet", f_tet_.data(), f_tet_.size(), 12},
                          {"joints", "joint", f_joint_.data(), compact_joints_ ? f_joint_.size() / 2 : f_joint_.size(),
                           compact_joints_ ? 9 : 18},
                          {"loads", "boundary face", f_face_.data(), f_face_.size(), 9}};
  if (crater_) {
    w.push_back({"loads", "wetted face (water on the crater)", crater_->slots(), 9 * crater_->wetted().faces().tet.size(), 9});
    if (const ContactForces* cf = crater_->contact_forces_state())
      w.push_back({"contact", "contact pair", cf->slots().data(), cf->slots().size(), 24});
  }
  w.push_back({"nodes", "node (velocity)", v_.data(), v_.size(), 3});
  w.push_back({"nodes", "node (position)", x_.data(), x_.size(), 3});
  std::string found = "no non-finite value located";
  for (const Where& k : w) {
    const int64_t i = first_nonfinite(k.data, k.n);
    if (i < 0) continue;
    found = cat("kernel ", k.kernel, ", ", k.item, " ", i / k.per, " (value ", k.data[i], ")");
    break;
  }
  throw NonFiniteError(cat("fdem: non-finite state at step ", step_, ", t = ", t_, " s: ", found,
                           "; the state was finite at step ", last_finite_check_,
                           " (checked every ", s_.finite_check_interval, " steps; ", dt_.describe(), ")"));
}

EnergyAudit Simulation::audit_now() {
  // Evaluate energies at the current positions without advancing: forces are recomputed
  // (pure function of x, v) but the joint history must not change, so save and restore it.
  std::vector<JointPointState> saved = jstate_;
  std::vector<double> saved_diss = diss_, saved_visc = visc_;
  std::vector<uint8_t> saved_damaged = jdamaged_;
  const int64_t saved_damaged_step = jdamaged_step_;
  compute_forces(true, false, compact_joints_, false);
  jdamaged_ = std::move(saved_damaged);
  jdamaged_step_ = saved_damaged_step;
  jstate_ = std::move(saved);
  diss_ = std::move(saved_diss);
  visc_ = std::move(saved_visc);
  std::fill(dw_ext_.begin(), dw_ext_.end(), 0.0);
  std::fill(dw_damp_.begin(), dw_damp_.end(), 0.0);
  const double ke = kinetic_energy(m_.mass.data(), v_.data(), m_.topo.n_nodes, scratch_);
  EnergyAudit a = make_audit(ke);
  a.time = t_;
  return a;
}

double Simulation::default_equilibrium_damping() const {
  // Critical damping of the fundamental mode of a column of the model's largest extent L:
  // omega_1 ~ pi c / (2 L), c = sqrt(E / rho) of the stiffest material.
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (int32_t i = 0; i < m_.topo.n_nodes; ++i)
    for (int d = 0; d < 3; ++d) {
      lo[d] = std::min(lo[d], m_.topo.x0[3 * i + d]);
      hi[d] = std::max(hi[d], m_.topo.x0[3 * i + d]);
    }
  const double len = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  double c = 0.0;
  for (const auto& l : m_.laws) c = std::max(c, std::sqrt(l.young / l.rho));
  return 2.0 * (M_PI * c / (2.0 * len));
}

int64_t Simulation::equilibrate(const EquilibriumSettings& eq) {
  if (!eq.enabled) return 0;
  frozen_time_ = true;
  const double saved = mass_damping_;
  mass_damping_ = eq.damping > 0.0 ? eq.damping : default_equilibrium_damping();
  // Quasi-static application: the loads (confinement, Pb, gravity) rise from 0 with a
  // half-cosine over 4 L / c (one period of the fundamental column mode, L / c = pi / c_auto).
  // A sudden step excites every mode, and the local ones, which mass damping hardly damps,
  // overshoot and broke weak joints of a hydrostatically loaded block (docs/fdem.md).
  const double ramp = 4.0 * M_PI / default_equilibrium_damping();
  std::vector<double> s0(m_.loads.size());
  std::vector<TimeFunction> scales(m_.loads.size());
  for (size_t i = 0; i < m_.loads.size(); ++i) {
    s0[i] = m_.loads[i].scale(kEquilibriumClock);
    scales[i] = m_.loads[i].scale;
    m_.loads[i].scale = TimeFunction{{0.0}, {0.0}};
  }
  const double g0[3] = {m_.gravity[0], m_.gravity[1], m_.gravity[2]};
  const auto apply = [&](double r) {
    for (size_t i = 0; i < s0.size(); ++i) m_.loads[i].scale.f[0] = r * s0[i];
    for (int d = 0; d < 3; ++d) m_.gravity[d] = r * g0[d];
    if (crater_) crater_->set_load_factor(r);
  };
  common::log_info("fdem") << "equilibrium phase: loads ramped over " << ramp << " s, mass damping "
                           << mass_damping_ << " 1/s, stop at KE < " << eq.ke_tolerance << " x stored energy";
  const int64_t start = step_;
  double tau = 0.0;
  const int check = std::max(1, s_.audit_interval);
  while (true) {
    apply(tau < ramp ? 0.5 * (1.0 - std::cos(M_PI * tau / ramp)) : 1.0);
    step();
    tau += dt_.dt;
    if (step_ % check != 0 || audits_.empty()) continue;
    const double ke = kinetic_energy(m_.mass.data(), v_.data(), m_.topo.n_nodes, scratch_);
    const EnergyAudit& a = audits_.back();
    const double stored = a.elastic + a.joint_elastic;
    if (tau >= std::max(eq.min_time, ramp) && ke <= eq.ke_tolerance * stored) break;
    if (const double now = omp_get_wtime(); now - last_thermo_ >= s_.thermo_interval) {
      last_thermo_ = now;  // progress of the damped phase, like the thermo line of the loading one
      common::log_info("fdem") << "equilibrium: damped time " << tau << " s (loads at "
                               << std::lround(100.0 * std::min(1.0, tau / ramp)) << " %), step " << step_ - start
                               << ", KE / stored " << (stored > 0.0 ? ke / stored : 0.0) << " (stop below "
                               << eq.ke_tolerance << "), wall " << now - wall_start_ << " s";
    }
    if (!(eq.max_time > 0.0) || tau > eq.max_time)
      throw common::NumericsError(cat("fdem: equilibrium not reached after ", tau,
                                      " s of damped time (KE ", ke, " J, stored ", stored,
                                      " J); raise fdem.equilibrium.max_time or the damping"));
  }
  apply(1.0);
  for (size_t i = 0; i < s0.size(); ++i) m_.loads[i].scale = std::move(scales[i]);
  std::fill(v_.begin(), v_.end(), 0.0);
  mass_damping_ = saved;
  frozen_time_ = false;
  common::log_info("fdem") << "equilibrium reached after " << step_ - start << " steps ("
                           << tau << " s damped time)";
  return step_ - start;
}

void Simulation::run(double end_time, const std::function<void(const Simulation&)>& observer,
                     int observer_interval) {
  const double steps = std::max(0.0, (end_time - t_) / dt_.dt);
  if (s_.audit_interval > 0)
    audits_.reserve(audits_.size() + static_cast<size_t>(steps / s_.audit_interval) + 4);
  while (t_ < end_time - 1e-12 * dt_.dt) {
    step();
    if (observer && observer_interval > 0 && step_ % observer_interval == 0) observer(*this);
    const double now = omp_get_wtime();
    if (now - last_thermo_ >= s_.thermo_interval) {
      last_thermo_ = now;
      common::log_info("fdem") << thermo_line();
    }
  }
}

std::string Simulation::thermo_line() const {
  char buf[256];
  const EnergyAudit* a = audits_.empty() ? nullptr : &audits_.back();
  std::snprintf(buf, sizeof buf,
                "t %.4e s  dt %.3e s  step %lld  KE %.4e J  broken %d  softening %d  "
                "removed fragments %d (%d tets)  residual %.2e  wall %.1f s",
                t_, dt_.dt, static_cast<long long>(step_), a ? a->kinetic : 0.0,
                a ? a->broken_joints : 0, a ? a->softening_joints : 0,
                crater_ ? crater_->removed_books().fragments : 0,
                crater_ ? crater_->removed_books().tets : 0, a ? a->relative : 0.0,
                omp_get_wtime() - wall_start_);
  return buf;
}

std::string Simulation::timing_table() const {
  const double total = times_.tets + times_.joints + times_.loads + times_.contact + times_.nodes +
                       times_.tets_nodes + times_.audit + times_.output + times_.fracture;
  const std::pair<const char*, double> rows[] = {
      {"tets", times_.tets},   {"joints", times_.joints}, {"loads", times_.loads}, {"contact", times_.contact},
      {"nodes", times_.nodes}, {"tets+nodes", times_.tets_nodes}, {"audit", times_.audit},
      {"output", times_.output}, {"fracture", times_.fracture}};
  std::string out = "kernel      wall [s]   share   per step [us]\n";
  char buf[128];
  for (const auto& r : rows) {
    std::snprintf(buf, sizeof buf, "%-10s %9.3f %6.1f %%  %12.2f\n", r.first, r.second,
                  total > 0 ? 100.0 * r.second / total : 0.0,
                  step_ > 0 ? 1e6 * r.second / static_cast<double>(step_) : 0.0);
    out += buf;
  }
  std::snprintf(buf, sizeof buf, "%-10s %9.3f  (%lld steps, %.3e tet updates/s)\n", "total",
                total, static_cast<long long>(step_),
                total > 0 ? static_cast<double>(step_) * m_.topo.tet_count() / total : 0.0);
  out += buf;
  if (crater_ && crater_->contact()) {
    const Crater::PairCounts& c = crater_->contact_pair_counts();
    const double n = c.candidates > 0 ? static_cast<double>(c.candidates) : 1.0;
    std::snprintf(buf, sizeof buf, "contact pairs: %lld candidate evaluations, %.1f %% skipped as apart, %.1f %% touching\n",
                  static_cast<long long>(c.candidates), 100.0 * static_cast<double>(c.skipped) / n,
                  100.0 * static_cast<double>(c.touching) / n);
    out += buf;
  }
  return out;
}

std::vector<double> Simulation::tet_stress() const {
  TetKernelView tk = model_tet_view(m_);
  tk.x = x_.data();
  tk.parallel_min = s_.parallel_min;
  std::vector<double> s(6 * static_cast<size_t>(tk.n_tets));
  tet_cauchy_stress(tk, s.data());
  return s;
}

std::vector<double> Simulation::joint_damage() const {
  std::vector<double> d(m_.topo.joint_count(), 0.0);
  for (int32_t j = 0; j < m_.topo.joint_count(); ++j) {
    double s = 0.0;
    for (int g = 0; g < kJointPoints; ++g) s += jstate_[kJointPoints * j + g].damage;
    d[j] = s / kJointPoints;
  }
  return d;
}

double axis_surface_deflection(const Simulation& sim) {
  const Topology& t = sim.model().topo;
  double sum = 0.0;
  int n = 0;
  for (int32_t i = 0; i < t.n_nodes; ++i)
    if (std::hypot(t.x0[3 * i], t.x0[3 * i + 1]) < 1e-12 && std::abs(t.x0[3 * i + 2]) < 1e-12) {
      sum += t.x0[3 * i + 2] - sim.x()[3 * i + 2];
      ++n;
    }
  return n > 0 ? sum / n : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace jetgroove::fdem
