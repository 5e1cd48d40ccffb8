// Checkpoint state of the crater chain (Crater members declared in crater.hpp's checkpoint
// block): the journal of refreshes, save and restore, with the contact state when on. The
// wetted surface keeps only the result of its incremental updates, so it is rebuilt by
// replaying them in order (docs/reliability.md).
#include <H5Cpp.h>

#include <algorithm>

#include "common/error.hpp"
#include "common/h5.hpp"
#include "common/log.hpp"
#include "fdem/checkpoint.hpp"
#include "fdem/crater.hpp"
#include "fdem/simulation.hpp"

namespace jetgroove::fdem {

void Crater::journal_refresh(CraterJournal& j) const {
  if (j.broken.empty()) j.broken.assign(broken_.size(), 0);
  if (j.removed.empty()) j.removed.assign(removed_.size(), 0);
  const size_t nb = j.broken_ids.size(), nr = j.removed_ids.size();
  for (size_t k = 0; k < broken_.size(); ++k)
    if (broken_[k] && !j.broken[k]) {
      j.broken[k] = 1;
      j.broken_ids.push_back(static_cast<int32_t>(k));
    }
  for (size_t k = 0; k < removed_.size(); ++k)
    if (removed_[k] && !j.removed[k]) {
      j.removed[k] = 1;
      j.removed_ids.push_back(static_cast<int32_t>(k));
    }
  if (j.broken_ids.size() == nb && j.removed_ids.size() == nr) return;
  // refresh() computes the openings only when joints broke; a removal reuses the last ones.
  if (j.broken_ids.size() > nb && !aperture_.empty()) {
    j.aperture_entry.push_back(static_cast<int32_t>(j.broken_off.size() - 1));
    j.apertures.insert(j.apertures.end(), aperture_.begin(), aperture_.end());
  }
  j.broken_off.push_back(static_cast<int32_t>(j.broken_ids.size()));
  j.removed_off.push_back(static_cast<int32_t>(j.removed_ids.size()));
}

void Crater::save_state(H5::Group& g) const {
  common::h5::set_attr(g, "events", static_cast<long long>(events_));
  common::h5::set_attr(g, "broken_joints", static_cast<long long>(n_broken_));
  common::h5::set_attr(g, "stale", static_cast<long long>(stale_ ? 1 : 0));
  common::h5::set_attr(g, "removed_energy", removed_energy_);
  ckpt::write_u8(g, "broken", broken_);
  ckpt::write_u8(g, "joint_off", joint_off_);
  ckpt::write_u8(g, "removed", removed_);
  ckpt::write_f64(g, "f_wet", f_wet_);
  ckpt::write_f64(g, "aperture", aperture_);
  // With filling the wetted surface is saved, not only replayed: the filled fractions too.
  // Its broken / removed flags are not: the replay of the breaks and removals rebuilds them.
  if (w_.filling_enabled()) {
    const WettedSurface::State ws = w_.state();
    H5::Group wg = g.createGroup("wetted");
    common::h5::set_attr(wg, "fill_time", t_fill_);
    common::h5::set_attr(wg, "next_wet_in", next_wet_in_);
    ckpt::write_u8(wg, "wet", ws.wet);
    ckpt::write_u8(wg, "flooded", ws.flooded);
    ckpt::write_u8(wg, "reached", ws.reached);
    ckpt::write_i32(wg, "pending", ws.pending);
    ckpt::write_i32(wg, "filling", ws.filling);
    ckpt::write_f64(wg, "fill", ws.fill);
  }
  const RemovedBooks& b = books_;
  ckpt::write_f64(g, "books", {static_cast<double>(b.fragments), static_cast<double>(b.tets), b.volume,
                               b.mass, b.momentum[0], b.momentum[1], b.momentum[2], b.kinetic_energy});
  if (cf_) {
    H5::Group cg = g.createGroup("contact");
    save_contact_state(cg);
  }
}

// The contact state. Derived data is rebuilt instead: the fragment groups from excluded_ and
// removed_, the incidence from the pairs and bonded entries; scratch (old lists, per-pair
// work of the last evaluation, detection buffers) is overwritten before it is read again.
void Crater::save_contact_state(H5::Group& g) const {
  namespace h5 = common::h5;
  h5::set_attr(g, "handed_over", static_cast<long long>(handed_over_));
  const std::pair<const char*, double> sums[] = {{"dissipated", contact_diss_}, {"damping_dissipated", contact_damp_},
                                                 {"work", contact_work_}, {"last_work_increment", last_contact_dw_},
                                                 {"power_minus", p_minus_}};
  for (const auto& [name, v] : sums) h5::set_attr(g, name, v);
  ckpt::write_u8(g, "excluded", excluded_);
  ckpt::write_i32(g, "paired", paired_);
  ckpt::write_u8(g, "participant", participant_);
  const ContactDetector::State d = det_->state();
  if (d.pairs != cf_->pairs())
    throw common::InternalError("Crater::save_state: detector and contact forces disagree on the pairs");
  ckpt::write_i32(g, "pairs", d.pairs);
  ckpt::write_f64(g, "x_last", d.x_last);
  h5::set_attr(g, "detector_forced", static_cast<long long>(d.forced ? 1 : 0));
  h5::set_attr(g, "detector_dense", static_cast<long long>(d.dense ? 1 : 0));
  h5::set_attr(g, "detections", static_cast<long long>(d.detections));
  h5::set_attr(g, "max_displacement", d.max_disp);
  h5::set_attr(g, "cell_size", d.cell);
  ckpt::write_f64(g, "friction_history", cf_->friction_history());
  ckpt::write_f64(g, "slots", cf_->slots());
  std::vector<int32_t> ids;  // per bonded entry: joint, 6 nodes
  std::vector<double> coef;  // per bonded entry: kn, kt, mu
  for (const BondedFace& b : cf_->bonded()) {
    ids.push_back(b.joint);
    ids.insert(ids.end(), b.nodes, b.nodes + 6);
    coef.insert(coef.end(), {b.kn, b.kt, b.mu});
  }
  ckpt::write_i32(g, "bonded_ids", ids);
  ckpt::write_f64(g, "bonded_coefficients", coef);
  ckpt::write_f64(g, "bonded_anchors", cf_->bonded_anchors());
}

namespace {

// The detector's saved state, checked against T tets and 3N coordinates (IoError otherwise).
ContactDetector::State read_detector_state(const H5::Group& g, size_t nt, size_t n3) {
  namespace h5 = common::h5;
  const auto bad = [&](const char* what) {
    throw common::IoError(common::cat(h5::where(g), ": inconsistent contact state (", what, ")"));
  };
  ContactDetector::State d;
  d.pairs = ckpt::read_i32(g, "pairs", ckpt::kAnySize);
  if (d.pairs.size() % 2 != 0) bad("pair list of odd length");
  for (size_t p = 0; p + 1 < d.pairs.size(); p += 2)
    if (d.pairs[p] < 0 || d.pairs[p] >= d.pairs[p + 1] || static_cast<size_t>(d.pairs[p + 1]) >= nt ||
        (p > 0 && (d.pairs[p - 2] > d.pairs[p] || (d.pairs[p - 2] == d.pairs[p] && d.pairs[p - 1] >= d.pairs[p + 1]))))
      bad("pair list");
  d.x_last = ckpt::read_f64(g, "x_last", ckpt::kAnySize);
  d.forced = h5::attr_int(g, "detector_forced") != 0;
  d.dense = h5::attr_int(g, "detector_dense") != 0;
  d.detections = h5::attr_int(g, "detections");
  d.max_disp = h5::attr_double(g, "max_displacement");
  d.cell = h5::attr_double(g, "cell_size");
  if ((d.detections > 0) == d.x_last.empty() || (!d.x_last.empty() && d.x_last.size() != n3))
    bad("detector reference positions");
  return d;
}

}  // namespace

void Crater::load_contact_state(const H5::Group& g) {
  namespace h5 = common::h5;
  const size_t nj = excluded_.size(), nt = removed_.size();
  const auto bad = [&](const char* what) {
    throw common::IoError(common::cat(h5::where(g), ": inconsistent contact state (", what, ")"));
  };
  excluded_ = ckpt::read_u8(g, "excluded", nj);
  paired_ = ckpt::read_i32(g, "paired", ckpt::kAnySize);
  participant_ = ckpt::read_u8(g, "participant", nt);
  for (size_t k = 0; k < paired_.size(); ++k)
    if (paired_[k] < 0 || static_cast<size_t>(paired_[k]) >= nj || (k > 0 && paired_[k - 1] >= paired_[k]))
      bad("paired joint ids");
  const ContactDetector::State d = read_detector_state(g, nt, 3 * inc_.offset.size() - 3);
  const size_t np = d.pairs.size() / 2;
  const std::vector<double> ft = ckpt::read_f64(g, "friction_history", 3 * np);
  const std::vector<int32_t> ids = ckpt::read_i32(g, "bonded_ids", 7 * paired_.size());
  const std::vector<double> coef = ckpt::read_f64(g, "bonded_coefficients", 3 * paired_.size());
  const std::vector<double> anchors = ckpt::read_f64(g, "bonded_anchors", 9 * paired_.size());
  const std::vector<double> slots = ckpt::read_f64(g, "slots", 24 * np + 18 * paired_.size());
  bonded_.resize(paired_.size());
  for (size_t q = 0; q < paired_.size(); ++q) {
    BondedFace& b = bonded_[q];
    b.joint = ids[7 * q];
    if (b.joint != paired_[q]) bad("bonded entries differ from the paired joints");
    std::copy_n(&ids[7 * q + 1], 6, b.nodes);
    for (int32_t n : b.nodes)
      if (n < 0 || static_cast<size_t>(n) + 1 >= inc_.offset.size()) bad("bonded node id");
    b.kn = coef[3 * q];
    b.kt = coef[3 * q + 1];
    b.mu = coef[3 * q + 2];
  }
  cf_->restore(d.pairs, ft, bonded_, anchors, slots);
  refresh_groups();  // from excluded_ and removed_; forces a detection, which d overrides
  det_->restore(d);
  handed_over_ = static_cast<int32_t>(h5::attr_int(g, "handed_over"));
  contact_diss_ = h5::attr_double(g, "dissipated");
  contact_damp_ = h5::attr_double(g, "damping_dissipated");
  contact_work_ = h5::attr_double(g, "work");
  last_contact_dw_ = h5::attr_double(g, "last_work_increment");
  p_minus_ = h5::attr_double(g, "power_minus");
}

void Crater::load_state(const H5::Group& g, const CraterJournal& j) {
  if (events_ != 0 || n_broken_ != 0)
    throw common::InternalError("Crater::load_state: the crater must be freshly constructed");
  const size_t nj = broken_.size(), nt = removed_.size();
  broken_ = ckpt::read_u8(g, "broken", nj);
  for (size_t k = 0; k < nj; ++k) intact_[k] = broken_[k] ? 0 : 1;
  joint_off_ = ckpt::read_u8(g, "joint_off", nj);
  removed_ = ckpt::read_u8(g, "removed", nt);
  f_wet_ = ckpt::read_f64(g, "f_wet", f_wet_.size());
  aperture_ = ckpt::read_f64(g, "aperture", aperture_.size());
  const std::vector<double> b = ckpt::read_f64(g, "books", 8);
  books_ = {static_cast<int32_t>(b[0]), static_cast<int32_t>(b[1]), b[2], b[3], {b[4], b[5], b[6]}, b[7]};
  events_ = static_cast<int32_t>(common::h5::attr_int(g, "events"));
  n_broken_ = static_cast<int32_t>(common::h5::attr_int(g, "broken_joints"));
  stale_ = common::h5::attr_int(g, "stale") != 0;
  removed_energy_ = common::h5::attr_double(g, "removed_energy");
  // Replay the wetted surface's updates in their original order (one call for the breaks of
  // a refresh, one for its removals, both with the openings refresh() had at that time).
  std::vector<double> open(aperture_.size(), 0.0);
  size_t next_ap = 0;
  for (size_t e = 0; e + 1 < j.broken_off.size(); ++e) {
    if (next_ap < j.aperture_entry.size() && j.aperture_entry[next_ap] == static_cast<int32_t>(e)) {
      std::copy_n(j.apertures.begin() + static_cast<std::ptrdiff_t>(next_ap * open.size()), open.size(), open.begin());
      ++next_ap;
    }
    const std::span<const int32_t> br(j.broken_ids.data() + j.broken_off[e], j.broken_ids.data() + j.broken_off[e + 1]);
    const std::span<const int32_t> rm(j.removed_ids.data() + j.removed_off[e], j.removed_ids.data() + j.removed_off[e + 1]);
    if (!br.empty()) w_.update(br, {}, open);
    if (!rm.empty()) w_.update({}, rm, open);
  }
  if (w_.filling_enabled() != g.nameExists("wetted"))
    throw common::ConfigError(common::cat(common::h5::where(g), ": fdem.fracture.fill_aperture is ",
                                          w_.filling_enabled() ? "on" : "off", " but the checkpoint was made with it ",
                                          w_.filling_enabled() ? "off" : "on"));
  if (w_.filling_enabled()) {
    const H5::Group wg = g.openGroup("wetted");
    const WettedSurface::State now = w_.state();
    t_fill_ = common::h5::attr_double(wg, "fill_time");
    // The time to the next crack's filling as of the last refresh, which the fast forward's
    // jump and the early stop read until the next refresh. A checkpoint without it (before
    // 2026-12-25) counts as "due now": neither jumps nor stops before that refresh recomputes it.
    next_wet_in_ = common::h5::has_attr(wg, "next_wet_in") ? common::h5::attr_double(wg, "next_wet_in") : 0.0;
    w_.set_state({ckpt::read_u8(wg, "wet", now.wet.size()), now.broken, now.removed,
                  ckpt::read_u8(wg, "flooded", now.flooded.size()),
                  ckpt::read_u8(wg, "reached", now.reached.size()), ckpt::read_i32(wg, "pending", ckpt::kAnySize),
                  ckpt::read_i32(wg, "filling", ckpt::kAnySize), ckpt::read_f64(wg, "fill", now.fill.size())},
                 common::h5::where(wg));
  }
  w_.active_wetted_faces(active_);
  if (cf_ && !g.nameExists("contact"))
    throw common::ConfigError(common::cat(common::h5::where(g), ": the run has fdem.contact.enabled but the "
                                          "checkpoint has no contact state (made with contact off)"));
  if (!cf_ && g.nameExists("contact"))
    throw common::ConfigError(common::cat(common::h5::where(g), ": the checkpoint has contact state but the "
                                          "run has fdem.contact.enabled off"));
  if (cf_) load_contact_state(g.openGroup("contact"));
}

}  // namespace jetgroove::fdem
