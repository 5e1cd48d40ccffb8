// The fracture-to-crater chain inside the solver: water pressure on the evolving wetted
// surface, fragments over unbroken joints, removal by policy (flags, no erasure) with the
// removed energy booked for the audit, and the crater record (crater.csv / crater.yaml).
#pragma once
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <limits>
#include <optional>

#include "fdem/fracture/contact_detector.hpp"
#include "fdem/fracture/contact_forces.hpp"
#include "fdem/fracture/crater_report.hpp"
#include "fdem/fracture/fracture_settings.hpp"
#include "fdem/fracture/fragments.hpp"
#include "fdem/fracture/wetted_surface.hpp"
#include "fdem/model.hpp"

namespace H5 {
class Group;  // checkpoint state (below)
}

namespace jetgroove::fdem {

struct CraterJournal;  // checkpoint state (fdem/simulation.hpp)

// Every face water could touch in the model's topology (the table of WettedSurface).
SurfaceFaces surface_of(const Topology& t);

// The solver arrays a refresh reads and edits (views into Simulation's state).
struct CraterSolverArrays {
  std::vector<double>& x;        // [3N] positions [m]
  std::vector<double>& v;        // [3N] velocities [m/s] (zeroed on removed nodes)
  std::vector<double>& f_tet;    // [12T] slots (zeroed for removed tets) [N]
  std::vector<double>& f_joint;  // [18J] slots (zeroed for joints of removed tets) [N]
  std::vector<double>& f_face;   // [9F] slots (zeroed for faces of removed tets) [N]
  std::vector<double>& e_tet;    // [T] strain energy at x [J] (must be current)
  std::vector<double>& e_joint;  // [J] joint elastic energy at x [J] (must be current)
  const std::vector<JointPointState>& joint_state;  // [3J]
};

class Crater {
public:
  // Takes the pressure load named water_load out of m.loads (error if absent): its faces
  // seed the wetted surface and its pressure (field or uniform value, times its time
  // function) acts on every active wetted face from then on.
  // An empty water_load means no water. contact: switch contact between tets with free
  // faces on (detection with the Verlet buffer, potential penalty, Coulomb friction).
  Crater(Model& m, const FractureSettings& fs, const CraterSettings& cs,
         const std::string& water_load, bool contact = false);

  // Contact (when on), every step: detection if needed, forces into contact slots at x, v
  // (v at n - 1/2) [m], [m/s]; books the power at v_{n-1/2} for the contact work.
  void contact_forces(const std::vector<double>& x, const std::vector<double>& v, double dt);
  // After the node update: power at v_{n+1/2}; contact work += -(P- + P+) / 2 dt.
  void book_contact_work(const std::vector<double>& v, double dt);
  bool contact() const { return cf_.has_value(); }
  // Joints whose tets are kept out of potential contact [J]: 1 = intact, or broken with its
  // faces still paired (the joint law keeps their compression, bonded friction adds Coulomb
  // friction); 0 = handed over to contact (broken and opened: the joint is switched off).
  const std::vector<uint8_t>& contact_excluded() const { return excluded_; }
  const std::vector<int32_t>& paired_joints() const { return paired_; }  // sorted ids
  int32_t handed_over() const { return handed_over_; }  // joints handed over so far
  // Cumulative friction + contact damping dissipation and contact damping alone [J] (the
  // audit's contact term contains them, plus the stored contact energy).
  double contact_dissipated() const { return contact_diss_; }
  double contact_damping_dissipated() const { return contact_damp_; }
  const ContactForces* contact_forces_state() const { return cf_ ? &*cf_ : nullptr; }
  const ContactDetector* contact_detector() const { return det_ ? &*det_ : nullptr; }
  // Counts of the last contact evaluation (touching and slipping pairs, bonded joints).
  const ContactTotals& last_contact_totals() const { return last_totals_; }
  // Candidate pairs summed over the contact evaluations of this invocation (not checkpointed):
  // all of them, those left out as apart, those touching [-].
  struct PairCounts {
    int64_t candidates = 0, skipped = 0, touching = 0;
  };
  const PairCounts& contact_pair_counts() const { return pair_counts_; }
  // Work done against the contact forces up to step n (half of step n's increment) [J] =
  // stored contact energy + friction and damping dissipation.
  double contact_work_at_audit() const { return contact_work_ - 0.5 * last_contact_dw_; }

  // Every step: pressure forces of the active wetted faces into slots() at x [3N] [m],
  // load time t [s]. Allocation-free.
  void pressure_forces(const double* x, double t);
  // Multiplies the water pressure [-] (the equilibrium phase ramps it from 0 to 1; 1 after).
  void set_load_factor(double f) { load_factor_ = f; }
  // True on the steps where refresh() must run: the first step when contact is on (pre-cut
  // joints get their pairing and friction from the start), then every removal_interval steps.
  bool due(int64_t step) const {
    return (step == 0 && cf_) || (step + 1) % fs_.removal_interval == 0;
  }
  // Finds joints broken since the last call, grows the wetted surface, refreshes the fragments
  // and removes those the policy selects: removed tets are flagged (tet_skip), their nodes held
  // (m.fixed) at rest, their slots zeroed, their joints switched off (joint_skip), boundary
  // loads drop their faces. Returns the energy taken out of the model [J] (kinetic, strain and
  // joint elastic energy of what was removed). Allocates only when something changed.
  double refresh(Model& m, const CraterSolverArrays& a);

  const Incidence& incidence() const { return inc_; }  // node -> slot 3 face + k
  const double* slots() const { return f_wet_.data(); }  // [9 NF] forces ON face nodes [N]
  const uint8_t* tet_skip() const { return removed_.data(); }    // [T] 1 = removed
  const uint8_t* joint_skip() const { return joint_off_.data(); }  // [J] 1 = off
  const WettedSurface& wetted() const { return w_; }
  const std::vector<int32_t>& active_faces() const { return active_; }
  const RemovedBooks& removed_books() const { return books_; }
  double removed_energy() const { return removed_energy_; }  // cumulative [J]
  int32_t removal_events() const { return events_; }
  int32_t broken_joints() const { return n_broken_; }
  // Crack filling: the load time at which the next crack is full at the rates of the last
  // refresh [s] (infinity when none is filling or filling is off). An absolute time: the last
  // refresh may lie a fast-forward jump back.
  double next_wetting_at() const { return t_fill_ + next_wet_in_; }
  const FractureSettings& settings() const { return fs_; }

  // --- Checkpoint state: definitions in fdem/crater_state.cpp (reliability helper) ---
  // Appends what refresh() changed since the journal's last entry (joints newly broken, tets
  // newly removed, the openings used), so that load_state can rebuild the wetted surface.
  void journal_refresh(CraterJournal& journal) const;
  // The chain's state into g (with contact on, also the contact state: pairs and friction
  // history, bonded entries and anchors, the detector's Verlet reference) and back, into a
  // Crater just constructed from the same model and settings.
  void save_state(H5::Group& g) const;
  void load_state(const H5::Group& g, const CraterJournal& journal);
  // --- end checkpoint state ---

  // Everything reported at time t [s] from the current state (refreshes the fragment table).
  CraterRecord record(const Model& m, const std::vector<double>& x,
                      const std::vector<JointPointState>& js, double t);

private:
  void save_contact_state(H5::Group& g) const;  // fdem/crater_state.cpp
  void load_contact_state(const H5::Group& g);
  bool scan_breaks(const std::vector<JointPointState>& js);
  void rebuild_active();
  void scale_crack_pressures(double scale);  // pq_ of crack faces: Pb + factor x increment
  double apply_removal(Model& m, const CraterSolverArrays& a);
  bool advance_filling(const Model& m, const CraterSolverArrays& a);  // true if faces were wetted
  bool crater_face(int32_t face) const;  // a boundary face or a void wall (not a crack face)
  void update_fill_sources(const Model& m);
  void source_range(const Model& m, int32_t joint);
  double front_span(const Model& m, int32_t joint);

  void refresh_participants(const Model& m);
  bool update_pairing(const Model& m, const CraterSolverArrays& a);
  void rebuild_bonded(const Model& m, const std::vector<double>& x);
  void refresh_groups();

  FractureSettings fs_;
  CraterSettings cs_;
  std::optional<ContactDetector> det_;
  std::optional<ContactForces> cf_;
  std::vector<uint8_t> participant_;  // [T]
  std::vector<uint8_t> excluded_;     // [J] 1 = kept out of potential contact
  std::vector<int32_t> paired_;       // broken joints with paired faces, sorted
  std::vector<BondedFace> bonded_;    // their friction entries (scratch)
  std::optional<Fragments> groups_;   // components over bonded joints (contact exclusion)
  std::vector<int32_t> tet_vertex_;   // [4T] mesh vertex of each tet corner
  int32_t handed_over_ = 0;
  double contact_diss_ = 0.0, contact_damp_ = 0.0;  // [J]
  ContactTotals last_totals_;
  PairCounts pair_counts_;
  double contact_work_ = 0.0, last_contact_dw_ = 0.0, p_minus_ = 0.0;  // [J], [J], [W]
  PressureLoad water_;           // the water load (field or uniform x scale)
  WettedSurface w_;
  Fragments fr_;
  Incidence inc_;
  std::vector<double> f_wet_;    // [9 NF] [N]
  std::vector<int32_t> active_;  // active wetted faces
  std::vector<double> xq_, pq_, fq_;  // [9 NF], [3 NF], [9 NF] scratch [m], [Pa], [N]
  std::vector<uint8_t> broken_, intact_, joint_off_, removed_, tet_wet_, node_fixed_;
  std::vector<int32_t> newly_broken_, new_tets_, rows_;
  std::vector<double> tet_mass_, aperture_;  // [T] [kg], [J] [m]
  std::vector<double> face_area_, opening_, free_;  // policy mobile: [NF] [m2], [J] [m], [rows] [-]
  RemovedBooks books_;
  double removed_energy_ = 0.0;
  double load_factor_ = 1.0;  // multiplies the water pressure [-]
  // Crack filling (fs_.fill_aperture > 0): per filling joint a face-A centroid [3] [m], the
  // water pressure there [Pa] and the fill increment [-] (scratch, reserved for every joint);
  // the load time of this step and of the last filling advance [s].
  std::vector<double> fill_x_, fill_p_, fill_d_;
  // fill_length `distance`: per joint the least and largest squared distance of its vertices
  // from the sources [2J] [m^2] and the source version they were computed for [J]; the
  // sources (active crater faces) and their reference centroids [3 per source] [m].
  std::vector<double> fill_d2_;
  std::vector<int32_t> fill_range_version_, src_faces_, src_scratch_;
  std::vector<double> src_x_;
  int32_t src_version_ = -1;
  double t_now_ = 0.0, t_fill_ = -1.0;
  double next_wet_in_ = std::numeric_limits<double>::infinity();
  int32_t events_ = 0, n_broken_ = 0;
  bool stale_ = true;  // fragments need a refresh before the next removal pass
};

// The crater-book role (kJointRoleNames) of every joint of m [J], from its tets' grains and
// its flaw flag (a homogeneous model is all macro).
std::vector<uint8_t> crater_joint_roles(const Model& m);

// A record without removal (the chain off): time t [s] and the broken joints of js [3J] by
// role (roles [J], crater_joint_roles) and failure mode.
CraterRecord joint_record(const std::vector<JointPointState>& js, const std::vector<uint8_t>& roles, double t);

// Writes crater.yaml as a flat map metric -> number (keys with units: max_depth_m, width_m,
// removed_volume_m3, removed_mass_kg, fragment_count, broken_joints, broken_tensile,
// broken_shear, end_time_s, removed_energy_J, ..., early_stopped (1 when fdem.time.early_stop
// ended the run at early_stop_time [s], else 0)) and crater_profile.csv (s_m, depth_m).
void write_crater_outputs(const std::filesystem::path& dir, const CraterRecord& r,
                          double removed_energy, double early_stop_time = -1.0);

}  // namespace jetgroove::fdem
