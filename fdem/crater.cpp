// The fracture-to-crater chain inside the solver (see crater.hpp).
#include "fdem/crater.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/error.hpp"
#include "common/files.hpp"
#include "common/log.hpp"
#include "fdem/granite/joint_roles.hpp"
#include "fdem/model_builder.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/fracture/parallel.hpp"
#include "fdem/fracture/removal_policy.hpp"

namespace jetgroove::fdem {

using common::cat;

namespace {

PressureLoad take_load(Model& m, const std::string& name) {
  if (name.empty()) return {};
  const auto it = std::find_if(m.loads.begin(), m.loads.end(),
                               [&](const PressureLoad& l) { return l.name == name; });
  if (it == m.loads.end())
    throw common::ConfigError(cat("fdem.fracture: no pressure load named \"", name,
                                  "\" to act on the wetted surface (with loads.jet it is \"jet\")"));
  PressureLoad l = std::move(*it);
  m.loads.erase(it);
  return l;
}

// node -> slots 3 f + k over every face of the table, ascending per node (faces in order).
Incidence face_incidence(const SurfaceFaces& s, int32_t n_nodes) {
  Incidence inc;
  inc.offset.assign(static_cast<size_t>(n_nodes) + 1, 0);
  for (int32_t n : s.nodes) ++inc.offset[n + 1];
  for (int32_t i = 0; i < n_nodes; ++i) inc.offset[i + 1] += inc.offset[i];
  inc.slot.resize(s.nodes.size());
  std::vector<int32_t> next(inc.offset.begin(), inc.offset.end() - 1);
  for (size_t p = 0; p < s.nodes.size(); ++p) inc.slot[next[s.nodes[p]]++] = static_cast<int32_t>(p);
  return inc;
}

}  // namespace

SurfaceFaces surface_of(const Topology& t) {
  return build_surface_faces(t.face_nodes, t.face_tet, t.joint_nodes, t.joint_tets, t.node_origin);
}

Crater::Crater(Model& m, const FractureSettings& fs, const CraterSettings& cs,
               const std::string& water_load, bool contact)
    : fs_(fs),
      cs_(cs),
      water_(take_load(m, water_load)),
      w_(surface_of(m.topo), m.topo.tet_count(), fs.aperture_threshold),
      fr_(m.topo.tet_nodes, m.topo.n_nodes, m.topo.joint_tets) {
  const int32_t nt = m.topo.tet_count(), nj = m.topo.joint_count();
  const size_t nf = static_cast<size_t>(w_.faces().count());
  w_.seed(water_.faces);
  inc_ = face_incidence(w_.faces(), m.topo.n_nodes);
  f_wet_.assign(9 * nf, 0.0);
  xq_.assign(9 * nf, 0.0);
  pq_.assign(3 * nf, 0.0);
  fq_.assign(9 * nf, 0.0);
  active_.reserve(nf);
  broken_.assign(nj, 0);
  intact_.assign(nj, 1);
  joint_off_.assign(nj, 0);
  removed_.assign(nt, 0);
  tet_wet_.assign(nt, 0);
  node_fixed_ = m.fixed;
  newly_broken_.reserve(nj);
  new_tets_.reserve(nt);
  rows_.reserve(nt);
  tet_mass_.resize(nt);
  for (int32_t t = 0; t < nt; ++t) tet_mass_[t] = m.laws[m.tet_material[t]].rho * m.geom.volume[t];
  if (fs_.aperture_threshold > 0.0) aperture_.assign(nj, 0.0);
  if (fs_.fill_aperture > 0.0) {
    w_.enable_filling();
    fill_x_.reserve(3 * static_cast<size_t>(nj));
    fill_p_.reserve(nj);
    fill_d_.reserve(nj);
    if (fs_.fill_by_distance) {
      fill_d2_.assign(2 * static_cast<size_t>(nj), 0.0);
      fill_range_version_.assign(nj, -1);
      src_faces_.reserve(nf);
      src_scratch_.reserve(nf);
      src_x_.reserve(3 * static_cast<size_t>(nf));
    }
  }
  if (fs_.removal.policy == RemovalPolicy::Mobile) {
    face_area_ = surface_face_areas(w_.faces(), m.topo.x0);
    opening_.assign(nj, 0.0);
    if (fs_.removal.open_aperture < 0.0) {
      double h = 0.0;
      for (double e : m.geom.h) h += e / static_cast<double>(nt);
      fs_.removal.open_aperture = 1e-4 * h;
    }
  }
 rebuild_active();
  if (contact) {
    double h = 0.0, young = 0.0;
    for (double e : m.geom.h) h += e / static_cast<double>(nt);
    for (const auto& l : m.laws) young = std::max(young, l.young);
    const double mu = fs_.friction ? *fs_.friction : (m.joint_props.empty() ? 0.0 : m.joint_props[0].tan_phi);
    excluded_.assign(nj, 1);
    paired_.reserve(nj);
    det_.emplace(m.topo.tet_nodes, m.topo.n_nodes, m.topo.joint_tets, fs_.buffer_factor * h);
    cf_.emplace(m.topo.tet_nodes, m.topo.n_nodes,
                ContactLaw{fs_.normal_penalty_factor * young, fs_.tangential_penalty_factor * young, mu,
                           fs_.normal_damping});
    cf_->set_skip_apart(fs_.skip_apart_contacts);
    tet_vertex_.resize(m.topo.tet_nodes.size());
    for (size_t k = 0; k < tet_vertex_.size(); ++k)
      tet_vertex_[k] = m.topo.node_origin[m.topo.tet_nodes[k]];
    groups_.emplace(m.topo.tet_nodes, m.topo.n_nodes, m.topo.joint_tets);
    refresh_groups();
    refresh_participants(m);
    common::log_info("fdem") << "contact: candidates "
                             << (fs_.all_contact_candidates ? "all" : "free_faces") << ", "
                             << std::count(participant_.begin(), participant_.end(), uint8_t{1}) << " of " << nt
                             << " tets take part in the detection"
                             << (fs_.skip_apart_contacts ? "" : "; every candidate pair evaluated at every step");
  }
  common::log_info("fdem") << "fracture: " << active_.size() << " wetted faces from load \""
                           << water_load << "\", removal policy "
                           << removal_policy_name(fs_.removal.policy) << " every "
                           << fs_.removal_interval << " steps";
}

void Crater::refresh_participants(const Model& m) {
  free_face_participants(m.topo.tet_count(), m.topo.face_tet, m.topo.joint_tets, intact_, removed_,
                         participant_);
  // fdem.contact.candidates: all, to measure what the free-face filter saves. A tet without a
  // free face is bonded to its face neighbours, so its extra pairs are apart, except where its
  // edge or vertex touches another fragment (docs/fdem.md, Performance, "Skip switches").
  if (fs_.all_contact_candidates)
    add_zone_participants(m.topo.tet_zone, static_cast<uint8_t>(Zone::Fracturable), removed_, participant_);
  det_->request_detection();
}

void Crater::contact_forces(const std::vector<double>& x, const std::vector<double>& v, double dt) {
  if (det_->update(x, participant_, excluded_)) cf_->set_pairs(det_->pairs());
  // The detector's displacement since its last detection bounds every node's since set_pairs.
  const ContactTotals& t = last_totals_ = cf_->compute(x, v, dt, det_->max_displacement());
  pair_counts_.candidates += cf_->pair_count();
  pair_counts_.skipped += t.skipped;
  pair_counts_.touching += t.touching;
  contact_diss_ += t.dissipated + t.damping_dissipated;
  contact_damp_ += t.damping_dissipated;
  p_minus_ = cf_->power(v);
}

// The hand-over. A joint whose points are all Broken keeps its compression in the joint law
// (same k_n as intact: the normal stiffness does not change at failure) and gets Coulomb
// friction from a bonded entry; its two tets stay out of potential contact, so nothing is
// counted twice. Once all its points are open, the broken law's force and energy are exactly
// zero: the joint is switched off and the faces go to potential contact, which starts at zero
// force too. So does a joint whose node pairs are wide apart (joint_gap_wide) while a point is
// still compressed: its gap measure no longer describes the faces, potential contact does; the
// compression energy it still stored is booked with the contact work. Joints of removed tets
// leave the list. Returns true if the list changed.
bool Crater::update_pairing(const Model& m, const CraterSolverArrays& a) {
  const size_t mid = paired_.size();
  paired_.insert(paired_.end(), newly_broken_.begin(), newly_broken_.end());
  const auto split = paired_.begin() + static_cast<std::ptrdiff_t>(mid);
  std::inplace_merge(paired_.begin(), split, paired_.end());
  bool changed = !newly_broken_.empty();
  std::erase_if(paired_, [&](int32_t j) {
    if (joint_off_[j]) {  // a tet of it was removed
      excluded_[j] = 0;
      return changed = true;
    }
    double xl[18];
    const int32_t* n = &m.topo.joint_nodes[6 * static_cast<size_t>(j)];
    for (int k = 0; k < 6; ++k)
      for (int d = 0; d < 3; ++d) xl[3 * k + d] = a.x[3 * n[k] + d];
    if (!bonded_open(xl) && !joint_gap_wide(joint_frame(xl), m.joint_h[j])) return false;
    joint_off_[j] = 1;
    excluded_[j] = 0;
    contact_work_ += a.e_joint[j];  // 0 for an open broken joint; a wide one's compression energy
    a.e_joint[j] = 0.0;  // no longer evaluated
    std::fill_n(a.f_joint.begin() + 18 * static_cast<size_t>(j), 18, 0.0);
    ++handed_over_;
    return changed = true;
  });
  return changed;
}

void Crater::rebuild_bonded(const Model& m, const std::vector<double>& x) {
  bonded_.resize(paired_.size());
  for (size_t q = 0; q < paired_.size(); ++q) {
    const int32_t j = paired_[q];
    const JointProps& p = m.joint_props[m.joint_prop[j]];
    BondedFace& b = bonded_[q];
    b.joint = j;
    std::copy_n(&m.topo.joint_nodes[6 * static_cast<size_t>(j)], 6, b.nodes);
    b.kn = p.normal_penalty / m.joint_h[j];
    b.kt = p.tangential_penalty / m.joint_h[j];
    b.mu = fs_.friction ? *fs_.friction : p.tan_phi;
  }
  cf_->set_bonded(bonded_, x);
  refresh_groups();
}

void Crater::refresh_groups() {
  groups_->refresh(excluded_, removed_);
  det_->set_groups(tet_vertex_, groups_->label());
}

void Crater::book_contact_work(const std::vector<double>& v, double dt) {
  last_contact_dw_ = -0.5 * (p_minus_ + cf_->power(v)) * dt;
  contact_work_ += last_contact_dw_;
}

void Crater::rebuild_active() {
  // Wetted faces stay wetted, so only faces of removed tets leave the active set: clear
  // their slots. Newly wetted faces are loaded from the next pressure evaluation on.
  for (int32_t f : active_)
    if (!w_.active(f)) std::fill_n(f_wet_.begin() + 9 * static_cast<size_t>(f), 9, 0.0);
  w_.active_wetted_faces(active_);
}

void Crater::pressure_forces(const double* x, double t) {
  t_now_ = t;
  const size_t n = active_.size();
  if (n == 0) return;
  const std::span<const double> xs(x, inc_.offset.size() * 3 - 3);
  face_quadrature_points(w_.faces(), active_, xs, std::span<double>(xq_.data(), 9 * n));
  const double scale = water_.scale(t) * load_factor_;
  if (water_.field) {
    water_.field(xq_.data(), 3 * n, t, pq_.data());
    for (size_t i = 0; i < 3 * n; ++i) pq_[i] *= scale;
  } else {
    std::fill_n(pq_.begin(), 3 * n, water_.pressure * scale);
  }
  if (fs_.crack_pressure_factor < 1.0) scale_crack_pressures(scale);
  face_pressure_forces(w_.faces(), active_, xs, std::span<const double>(pq_.data(), 3 * n),
                       std::span<double>(fq_.data(), 9 * n));
  for (size_t i = 0; i < n; ++i)
    std::copy_n(fq_.begin() + 9 * i, 9, f_wet_.begin() + 9 * static_cast<size_t>(active_[i]));
}

// Crack faces (a broken joint's side whose partner tet is still there) keep the still pressure
// plus crack_pressure_factor of the jet's increment: p = scale (Pb + k (p_field - Pb)).
void Crater::scale_crack_pressures(double scale) {
  const double pb = fs_.still_pressure * scale, k = fs_.crack_pressure_factor;
  for (size_t i = 0; i < active_.size(); ++i) {
    if (crater_face(active_[i])) continue;
    for (int q = 0; q < 3; ++q) pq_[3 * i + q] = pb + k * (pq_[3 * i + q] - pb);
  }
}

// Centroid c [3] of the triangle of nodes nd [3] at positions x [3N].
static void triangle_centroid(const double* x, const int32_t* nd, double* c) {
  for (int k = 0; k < 3; ++k) c[k] = (x[3 * nd[0] + k] + x[3 * nd[1] + k] + x[3 * nd[2] + k]) / 3.0;
}

bool Crater::crater_face(int32_t f) const {
  const SurfaceFaces& sf = w_.faces();
  if (f < sf.n_boundary) return true;
  const int32_t side = (f - sf.n_boundary) % 2;
  return removed_[sf.tet[side == 0 ? f + 1 : f - 1]] != 0;  // a void wall
}

// The water's sources for fill_length `distance`: the active crater faces (wetted boundary
// faces and void walls; filled cracks are not sources) and their reference centroids. A new
// source set invalidates every joint's distance.
void Crater::update_fill_sources(const Model& m) {
  src_scratch_.clear();
  for (int32_t f : active_)
    if (crater_face(f)) src_scratch_.push_back(f);
  if (src_version_ >= 0 && src_scratch_ == src_faces_) return;
  src_faces_.swap(src_scratch_);
  ++src_version_;
  const SurfaceFaces& sf = w_.faces();
  src_x_.resize(3 * src_faces_.size());
  for (size_t i = 0; i < src_faces_.size(); ++i)
    triangle_centroid(m.topo.x0.data(), &sf.nodes[3 * static_cast<size_t>(src_faces_[i])], &src_x_[3 * i]);
}

// The least and largest squared distance [m^2] of joint j's face-A vertices (reference
// positions) from the nearest source centroid, into fill_d2_ (infinity without sources).
void Crater::source_range(const Model& m, int32_t j) {
  double lo = std::numeric_limits<double>::infinity(), hi = lo;
  if (!src_faces_.empty()) {
    hi = 0.0;
    for (int v = 0; v < 3; ++v) {
      const double* p = &m.topo.x0[3 * static_cast<size_t>(m.topo.joint_nodes[6 * static_cast<size_t>(j) + v])];
      double d2 = std::numeric_limits<double>::infinity();
      for (size_t i = 0; i < src_faces_.size(); ++i) {
        const double dx = src_x_[3 * i] - p[0], dy = src_x_[3 * i + 1] - p[1], dz = src_x_[3 * i + 2] - p[2];
        d2 = std::min(d2, dx * dx + dy * dy + dz * dz);
      }
      lo = std::min(lo, d2);
      hi = std::max(hi, d2);
    }
  }
  fill_d2_[2 * static_cast<size_t>(j)] = lo;
  fill_d2_[2 * static_cast<size_t>(j) + 1] = hi;
  fill_range_version_[j] = src_version_;
}

// The span [m^2] of squared distances the front crosses in listed joint j: from where it enters
// (d_min^2 next to a crater face, else the farthest d_max^2 of the wetted cracks beside it now,
// as the water comes through them) to its own d_max^2. A face in line behind a wetted one has
// no span, so along any chain of joints the spans add up to the front's d^2. A function of the
// current state only (recomputed at every refresh), so a resumed run fills as the whole one.
double Crater::front_span(const Model& m, int32_t j) {
  const SurfaceFaces& sf = w_.faces();
  const double lo = fill_d2_[2 * static_cast<size_t>(j)], hi = fill_d2_[2 * static_cast<size_t>(j) + 1];
  if (std::isinf(hi)) return hi;  // no sources: it does not fill
  double entry = lo;
  for (int s = 0; s < 2; ++s) {
    const int32_t face = sf.joint_face(j, s);
    for (int32_t q = sf.adj_off[face]; q < sf.adj_off[face + 1]; ++q) {
      const int32_t g = sf.adj[q];
      if (!w_.wetted()[g] || !w_.active(g)) continue;
      if (crater_face(g)) return hi - lo;
      const int32_t jn = sf.joint[g];
      if (fill_range_version_[jn] != src_version_) source_range(m, jn);
      entry = std::max(entry, fill_d2_[2 * static_cast<size_t>(jn) + 1]);
    }
  }
  return hi - std::min(entry, hi);
}

// Adds to every filling crack the fraction it filled since the last refresh, dt over its
// filling time: Poiseuille flow through a slot of aperture w (fs_.fill_aperture, or the crack's
// opening if larger with fill_width `opening`) under the jet's increment dp above Pb at its
// face-A centroid. fill_length `hop`: 12 mu L^2 / (w^2 dp) over the joint's size L. `distance`:
// the time a front fed from the crater faces, at distance x moving at w^2 dp / (12 mu x), takes
// across the joint (front_span), 6 mu (d_max^2 - d_entry^2) / (w^2 dp) (a joint with no span
// fills at once).
bool Crater::advance_filling(const Model& m, const CraterSolverArrays& a) {
  if (!w_.filling_enabled()) return false;
  // From the first call on; never negative (the equilibrium's load clock is not the jet's).
  const double dt = t_fill_ < 0.0 ? 0.0 : std::max(0.0, t_now_ - t_fill_);
  t_fill_ = t_now_;
  const std::vector<int32_t>& list = w_.filling();
  const size_t n = list.size();
  next_wet_in_ = std::numeric_limits<double>::infinity();
  if (n == 0) return false;
  fill_x_.resize(3 * n);
  fill_p_.resize(n);
  fill_d_.resize(n);
  for (size_t k = 0; k < n; ++k)
    triangle_centroid(a.x.data(), &m.topo.joint_nodes[6 * static_cast<size_t>(list[k])], &fill_x_[3 * k]);
  const double scale = water_.scale(t_now_) * load_factor_;
  if (water_.field)
    water_.field(fill_x_.data(), n, t_now_, fill_p_.data());
  else
    std::fill(fill_p_.begin(), fill_p_.end(), water_.pressure);
  const double pb = fs_.still_pressure * scale;
  if (fs_.fill_by_distance) {
    update_fill_sources(m);
    const int64_t nn = static_cast<int64_t>(n);
    // Each item scans every source: worth a thread from a few dozen on.
#pragma omp parallel for schedule(static) if(nn >= kParallelMinPairs)
    for (int64_t k = 0; k < nn; ++k)
      if (fill_range_version_[list[k]] != src_version_) source_range(m, list[k]);
  }
  for (size_t k = 0; k < n; ++k) {
    const int32_t j = list[k];
    const double w = fs_.fill_width_fixed
                         ? fs_.fill_aperture
                         : std::max(fs_.fill_aperture, joint_aperture(&m.topo.joint_nodes[6 * static_cast<size_t>(j)], a.x.data()));
    const double h = m.joint_h[j];
    const double dp = std::max(0.0, fill_p_[k] * scale - pb);
    double rate = w * w * dp / (12.0 * fs_.fill_viscosity * h * h);  // [1/s]
    if (fs_.fill_by_distance) {
      const double span = front_span(m, j);  // serial: it may fill in the ranges of wetted neighbours
      rate = dp <= 0.0 ? 0.0 : span > 0.0 ? w * w * dp / (6.0 * fs_.fill_viscosity * span)
                                          : std::numeric_limits<double>::infinity();
    }
    fill_d_[k] = std::isinf(rate) ? 1.0 : dt * rate;
    const double left = 1.0 - w_.filled(j) - fill_d_[k];
    if (left > 0.0 && rate > 0.0) next_wet_in_ = std::min(next_wet_in_, left / rate);
  }
  return w_.advance_filling(fill_d_, aperture_) > 0;
}

bool Crater::scan_breaks(const std::vector<JointPointState>& js) {
  newly_broken_.clear();
  const int32_t nj = static_cast<int32_t>(broken_.size());
  for (int32_t j = 0; j < nj; ++j) {
    if (broken_[j]) continue;
    bool all = true;
    for (int g = 0; g < kJointPoints; ++g) all = all && js[kJointPoints * j + g].status == JointStatus::Broken;
    if (!all) continue;
    broken_[j] = 1;
    intact_[j] = 0;
    newly_broken_.push_back(j);
  }
  n_broken_ += static_cast<int32_t>(newly_broken_.size());
  return !newly_broken_.empty();
}

double Crater::refresh(Model& m, const CraterSolverArrays& a) {
  const bool broke = scan_breaks(a.joint_state);
  if (broke) {
    stale_ = true;
    if (!aperture_.empty()) joint_apertures(m.topo.joint_nodes, a.x, aperture_);
    w_.update(newly_broken_, {}, aperture_);
  }
  const bool filled = advance_filling(m, a);
  const int32_t before = events_;
  double e = 0.0;
  if (stale_) e = apply_removal(m, a);
  if (broke || filled || events_ != before) {
    rebuild_active();
    if (cf_) refresh_participants(m);
  }
  if (cf_ && update_pairing(m, a)) {
    rebuild_bonded(m, a.x);
  } else if (cf_ && events_ != before) {
    refresh_groups();  // a removal can split a component
  }
  return e;
}

double Crater::apply_removal(Model& m, const CraterSolverArrays& a) {
  const Topology& topo = m.topo;
  fr_.refresh(intact_, removed_);
  w_.wetted_tets(tet_wet_);
  fr_.summarize(m.geom.volume, node_fixed_, tet_wet_, a.x, topo.x0);
  const bool mobile = fs_.removal.policy == RemovalPolicy::Mobile;
  if (mobile) {
    joint_apertures(topo.joint_nodes, a.x, opening_);
    fragment_free_fractions(fr_, w_.faces(), face_area_, intact_, removed_, w_.wetted(), opening_,
                            fs_.removal.open_aperture, free_);
  }
  select_removals(fs_.removal, fr_, rows_, free_);
  if (rows_.empty()) {
    // Only free and mobile can select later without a new break (the fragment must move or
    // its cracks open).
    stale_ = (fs_.removal.policy == RemovalPolicy::Free || mobile) && fragment_sizes(fr_).detached > 0;
    return 0.0;
  }
  new_tets_.clear();
  const double ke0 = books_.kinetic_energy;
  remove_fragments(fr_, rows_, topo.tet_nodes, m.geom.volume, tet_mass_, a.v, removed_, new_tets_, books_);
  double e = books_.kinetic_energy - ke0;
  for (int32_t t : new_tets_) {
    e += a.e_tet[t];
    a.e_tet[t] = 0.0;
    std::fill_n(a.f_tet.begin() + 12 * static_cast<size_t>(t), 12, 0.0);
    for (int c = 0; c < 4; ++c) {
      const int32_t n = topo.tet_nodes[4 * t + c];
      m.fixed[n] = kFixAll;  // the nodes stay where they were, at rest, out of every kernel
      for (int d = 0; d < 3; ++d) a.v[3 * n + d] = 0.0;
    }
  }
  for (int32_t j = 0; j < topo.joint_count(); ++j) {
    if (joint_off_[j] || !(removed_[topo.joint_tets[2 * j]] || removed_[topo.joint_tets[2 * j + 1]]))
      continue;
    joint_off_[j] = 1;
    e += a.e_joint[j];
    a.e_joint[j] = 0.0;
    std::fill_n(a.f_joint.begin() + 18 * static_cast<size_t>(j), 18, 0.0);
  }
  for (PressureLoad& l : m.loads)
    std::erase_if(l.faces, [&](int32_t f) {
      const bool gone = removed_[topo.face_tet[f]] != 0;
      if (gone) std::fill_n(a.f_face.begin() + 9 * static_cast<size_t>(f), 9, 0.0);
      return gone;
    });
  w_.update({}, new_tets_, aperture_);
  ++events_;
  removed_energy_ += e;
  stale_ = true;  // flooded voids may expose further fragments
  common::log_info("fdem") << "fracture: removed " << rows_.size() << " fragments ("
                           << new_tets_.size() << " tets, " << e << " J); total "
                           << books_.tets << " tets, " << books_.volume << " m3";
  return e;
}

CraterRecord Crater::record(const Model& m, const std::vector<double>& x,
                            const std::vector<JointPointState>& js, double t) {
  fr_.refresh(intact_, removed_);
  w_.wetted_tets(tet_wet_);
  fr_.summarize(m.geom.volume, node_fixed_, tet_wet_, x, m.topo.x0);
  CraterRecord r;
  r.time = t;
  r.metrics = crater_metrics(cs_, m.topo.tet_nodes, m.topo.x0, removed_, m.geom.volume, tet_mass_);
  r.fragments = fragment_sizes(fr_);
  r.joints = joint_record(js, crater_joint_roles(m), t).joints;
  r.removed = books_;
  r.wetted_faces = static_cast<int32_t>(active_.size());
  return r;
}

std::vector<uint8_t> crater_joint_roles(const Model& m) {
  std::vector<uint8_t> r(m.topo.joint_count(), 3);
  if (static_cast<int32_t>(m.tet_grain.size()) != m.topo.tet_count()) return r;  // no grains at all
  const std::vector<uint8_t> roles = joint_role_labels(m), flaws = joint_flaw_labels(m, roles);
  for (size_t j = 0; j < r.size(); ++j) {
    const auto role = static_cast<JointRole>(roles[j]);
    r[j] = flaws[j]                         ? 2
           : role == JointRole::IntraGrain  ? 0
           : is_microstructure_role(role)   ? 1
                                            : 3;
  }
  return r;
}

CraterRecord joint_record(const std::vector<JointPointState>& js, const std::vector<uint8_t>& role, double t) {
  const size_t nj = js.size() / kJointPoints;
  std::vector<uint8_t> broken(nj, 0), mode(nj, 0);
  for (size_t j = 0; j < nj; ++j) {
    int nb = 0;
    for (int g = 0; g < kJointPoints; ++g) {
      nb += js[kJointPoints * j + g].status == JointStatus::Broken;
      mode[j] |= static_cast<uint8_t>(js[kJointPoints * j + g].mode);
    }
    broken[j] = nb == kJointPoints;
  }
  CraterRecord r;
  r.time = t;
  r.joints = count_broken_joints(broken, role, mode);
  return r;
}

namespace {
std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line.substr(0, line.find('\n')));
  for (std::string item; std::getline(ss, item, ',');) out.push_back(item);
  return out;
}
}  // namespace

void write_crater_outputs(const std::filesystem::path& dir, const CraterRecord& r,
                          double removed_energy, double early_stop_time) {
  const auto keys = split(crater_csv_header()), vals = split(crater_csv_row(r));
  std::ostringstream os;
  os.precision(10);
  os << "# Crater metrics at the end of the fdem run (docs/fdem.md, Crater); SI units in the keys.\n";
  for (size_t i = 0; i < keys.size() && i < vals.size(); ++i) os << keys[i] << ": " << vals[i] << "\n";
  os << "fragment_count: " << r.fragments.count << "\n"
     << "end_time_s: " << r.time << "\n"
     << "removed_energy_J: " << removed_energy << "\n"
     << "largest_fragment_volume_m3: " << (r.fragments.volumes.empty() ? 0.0 : r.fragments.volumes[0]) << "\n"
     << "early_stopped: " << (early_stop_time >= 0.0 ? 1 : 0) << "\n";
  common::write_file_atomic(dir / "crater.yaml", os.str());
  std::ostringstream p;
  p.precision(10);
  p << "s_m,depth_m\n";
  for (size_t i = 0; i < r.metrics.profile_s.size(); ++i)
    p << r.metrics.profile_s[i] << "," << r.metrics.profile_depth[i] << "\n";
  common::write_file_atomic(dir / "crater_profile.csv", p.str());
}

}  // namespace jetgroove::fdem
