// Checkpoint state of the crater chain (Crater members declared in crater.hpp's checkpoint
// block): the journal of refreshes, save and restore. The wetted surface keeps only the result
// of its incremental updates, so it is rebuilt by replaying them in order (docs/reliability.md).
#include <H5Cpp.h>

#include <algorithm>

#include "common/error.hpp"
#include "common/h5.hpp"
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
  if (cf_)
    throw common::ConfigError("fdem.checkpoint: checkpoints with fdem.contact.enabled are not "
                              "supported yet (the contact pair state is not saved)");
  common::h5::set_attr(g, "events", static_cast<long long>(events_));
  common::h5::set_attr(g, "broken_joints", static_cast<long long>(n_broken_));
  common::h5::set_attr(g, "stale", static_cast<long long>(stale_ ? 1 : 0));
  common::h5::set_attr(g, "removed_energy", removed_energy_);
  ckpt::write_u8(g, "broken", broken_);
  ckpt::write_u8(g, "joint_off", joint_off_);
  ckpt::write_u8(g, "removed", removed_);
  ckpt::write_f64(g, "f_wet", f_wet_);
  ckpt::write_f64(g, "aperture", aperture_);
  const RemovedBooks& b = books_;
  ckpt::write_f64(g, "books", {static_cast<double>(b.fragments), static_cast<double>(b.tets), b.volume,
                               b.mass, b.momentum[0], b.momentum[1], b.momentum[2], b.kinetic_energy});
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
  w_.active_wetted_faces(active_);
}

}  // namespace jetgroove::fdem
