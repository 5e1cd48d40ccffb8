// Binned contact detection (see contact_detector.hpp and docs/fdem.md "Contact").
#include "fdem/fracture/contact_detector.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "common/error.hpp"
#include "fdem/fracture/parallel.hpp"

namespace jetgroove::fdem {
namespace {

// Spatial hash of an integer cell: the cell grid is unbounded, the table holds O(P) buckets,
// so memory stays proportional to the element count whatever the extent of the domain.
inline uint32_t cell_hash(int32_t ix, int32_t iy, int32_t iz, uint32_t mask) {
  const uint32_t h = static_cast<uint32_t>(ix) * 73856093u ^ static_cast<uint32_t>(iy) * 19349663u ^
                     static_cast<uint32_t>(iz) * 83492791u;
  return (h ^ (h >> 16)) & mask;
}

inline bool boxes_overlap(const double* a, const double* b) {
  return a[0] <= b[3] && b[0] <= a[3] && a[1] <= b[4] && b[1] <= a[4] && a[2] <= b[5] &&
         b[2] <= a[5];
}

}  // namespace

ContactDetector::ContactDetector(std::span<const int32_t> tet_nodes, int32_t n_nodes,
                                 std::span<const int32_t> joint_tets, double buffer)
    : tet_nodes_(tet_nodes.begin(), tet_nodes.end()),
      n_nodes_(n_nodes),
      n_tets_(static_cast<int32_t>(tet_nodes.size() / 4)),
      buffer_(buffer) {
  if (tet_nodes.size() % 4 != 0 || joint_tets.size() % 2 != 0)
    throw common::ConfigError("ContactDetector: tet_nodes must hold 4T ids and joint_tets 2J ids");
  if (!(buffer > 0.0) || !std::isfinite(buffer))
    throw common::ConfigError("ContactDetector: buffer must be a positive length [m], got " +
                              std::to_string(buffer));
  for (int32_t id : tet_nodes_)
    if (id < 0 || id >= n_nodes)
      throw common::ConfigError("ContactDetector: tet node id " + std::to_string(id) +
                                " outside [0, " + std::to_string(n_nodes) + ")");
  const int32_t nj = static_cast<int32_t>(joint_tets.size() / 2);
  joint_off_.assign(n_tets_ + 1, 0);
  for (int32_t t : joint_tets) {
    if (t < 0 || t >= n_tets_)
      throw common::ConfigError("ContactDetector: joint tet id " + std::to_string(t) +
                                " outside [0, " + std::to_string(n_tets_) + ")");
    ++joint_off_[t + 1];
  }
  for (int32_t t = 0; t < n_tets_; ++t) joint_off_[t + 1] += joint_off_[t];
  joint_of_.resize(2 * nj);
  joint_other_.resize(2 * nj);
  std::vector<int32_t> fill(joint_off_.begin(), joint_off_.end() - 1);
  for (int32_t j = 0; j < nj; ++j)
    for (int s = 0; s < 2; ++s) {
      const int32_t t = joint_tets[2 * j + s];
      joint_of_[fill[t]] = j;
      joint_other_[fill[t]++] = joint_tets[2 * j + 1 - s];
    }
}

void ContactDetector::check_sizes(std::span<const double> x, std::span<const uint8_t> participant,
                                  std::span<const uint8_t> joint_intact) const {
  if (x.size() != 3 * static_cast<size_t>(n_nodes_) ||
      participant.size() != static_cast<size_t>(n_tets_) ||
      (!joint_intact.empty() && joint_intact.size() != joint_of_.size() / 2))
    throw common::InternalError("ContactDetector: x must be 3N, participant T and joint_intact J "
                                "(or empty) long");
}

double ContactDetector::displacement(std::span<const double> x) const {
  double m2 = 0.0;
#pragma omp parallel for reduction(max : m2) schedule(static) if(n_nodes_ >= kParallelMinCheap)
  for (int32_t i = 0; i < n_nodes_; ++i) {
    const double dx = x[3 * i] - x_last_[3 * i], dy = x[3 * i + 1] - x_last_[3 * i + 1],
                 dz = x[3 * i + 2] - x_last_[3 * i + 2];
    m2 = std::max(m2, dx * dx + dy * dy + dz * dz);
  }
  return std::sqrt(m2);
}

bool ContactDetector::update(std::span<const double> x, std::span<const uint8_t> participant,
                             std::span<const uint8_t> joint_intact) {
  check_sizes(x, participant, joint_intact);
  if (!forced_ && detections_ > 0) {
    max_disp_ = displacement(x);
    if (max_disp_ <= 0.5 * buffer_) return false;
  }
  detect(x, participant, joint_intact);
  return true;
}

bool ContactDetector::excluded(int32_t a, int32_t b, std::span<const uint8_t> joint_intact) const {
  const int32_t* na = &tet_nodes_[4 * a];
  const int32_t* nb = &tet_nodes_[4 * b];
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k)
      if (na[i] == nb[k]) return true;
  bool joined = false;  // by a joint that is not intact (handed over to contact)
  if (!joint_intact.empty())
    for (int32_t s = joint_off_[a]; s < joint_off_[a + 1]; ++s) {
      if (joint_other_[s] != b) continue;
      if (joint_intact[joint_of_[s]]) return true;
      joined = true;
    }
  if (joined || group_.empty() || group_[a] < 0 || group_[a] != group_[b]) return false;
  const int32_t* va = &tet_vertex_[4 * a];
  const int32_t* vb = &tet_vertex_[4 * b];
  for (int i = 0; i < 4; ++i)
    for (int k = 0; k < 4; ++k)
      if (va[i] == vb[k]) return true;
  return false;
}

void ContactDetector::set_groups(std::span<const int32_t> tet_vertex, std::span<const int32_t> group) {
  if (!group.empty() && (group.size() != static_cast<size_t>(n_tets_) ||
                         tet_vertex.size() != 4 * static_cast<size_t>(n_tets_)))
    throw common::InternalError("ContactDetector::set_groups: expected 4T vertex ids and T labels");
  tet_vertex_.assign(tet_vertex.begin(), tet_vertex.end());
  group_.assign(group.begin(), group.end());
  forced_ = true;
}

ContactDetector::State ContactDetector::state() const {
  return State{pairs_, x_last_, forced_, detections_, max_disp_, cell_, dense_};
}

void ContactDetector::restore(const State& s) {
  if (s.pairs.size() % 2 != 0 || (s.detections > 0) != !s.x_last.empty() ||
      (!s.x_last.empty() && s.x_last.size() != 3 * static_cast<size_t>(n_nodes_)))
    throw common::InternalError("ContactDetector::restore: inconsistent pair list or positions");
  for (int32_t t : s.pairs)
    if (t < 0 || t >= n_tets_) throw common::InternalError("ContactDetector::restore: tet id out of range");
  pairs_ = s.pairs;
  x_last_ = s.x_last;
  forced_ = s.forced;
  detections_ = s.detections;
  max_disp_ = s.max_disp;
  cell_ = s.cell;
  dense_ = s.dense;
}

void ContactDetector::build_boxes(std::span<const double> x) {
  const int32_t np = static_cast<int32_t>(part_.size());
  box_.resize(6 * static_cast<size_t>(np));
  const double h = 0.5 * buffer_;
  double ext = 0.0, lo0 = std::numeric_limits<double>::infinity(), lo1 = lo0, lo2 = lo0;
#pragma omp parallel for reduction(max : ext) reduction(min : lo0, lo1, lo2) schedule(static) if(np >= kParallelMinCheap)
  for (int32_t i = 0; i < np; ++i) {
    const int32_t* n = &tet_nodes_[4 * part_[i]];
    double* b = &box_[6 * i];
    for (int k = 0; k < 3; ++k) {
      double lo = x[3 * n[0] + k], hi = lo;
      for (int c = 1; c < 4; ++c) {
        lo = std::min(lo, x[3 * n[c] + k]);
        hi = std::max(hi, x[3 * n[c] + k]);
      }
      b[k] = lo - h;
      b[3 + k] = hi + h;
      ext = std::max(ext, b[3 + k] - b[k]);
    }
    lo0 = std::min(lo0, 0.5 * (b[0] + b[3]));
    lo1 = std::min(lo1, 0.5 * (b[1] + b[4]));
    lo2 = std::min(lo2, 0.5 * (b[2] + b[5]));
  }
  // Two overlapping boxes have centres at most the largest extent apart on each axis, so with
  // cells of that size they sit in the same or adjacent cells.
  cell_ = ext;
  origin_[0] = lo0;
  origin_[1] = lo1;
  origin_[2] = lo2;
}

// Dense grid when it holds at most kDenseFactor cells per participant (neighbouring cells
// are then neighbours in memory), spatial hash otherwise: memory stays O(P) either way.
constexpr int64_t kDenseFactor = 4;

uint32_t ContactDetector::bucket_index(int32_t ix, int32_t iy, int32_t iz) const {
  if (!dense_) return cell_hash(ix, iy, iz, mask_);
  if (ix < 0 || iy < 0 || iz < 0 || ix >= n_cell_[0] || iy >= n_cell_[1] || iz >= n_cell_[2])
    return UINT32_MAX;
  return static_cast<uint32_t>(ix + n_cell_[0] * (iy + n_cell_[1] * iz));
}

void ContactDetector::bucket() {
  const int32_t np = static_cast<int32_t>(part_.size());
  cell_xyz_.resize(3 * static_cast<size_t>(np));
  bucket_of_.resize(np);
  const double inv = 1.0 / cell_;
  int32_t hi0 = 0, hi1 = 0, hi2 = 0;
#pragma omp parallel for reduction(max : hi0, hi1, hi2) schedule(static) if(np >= kParallelMinCheap)
  for (int32_t i = 0; i < np; ++i) {
    const double* b = &box_[6 * i];
    int32_t* c = &cell_xyz_[3 * i];
    for (int k = 0; k < 3; ++k) {
      const double u = std::floor((0.5 * (b[k] + b[3 + k]) - origin_[k]) * inv);
      c[k] = static_cast<int32_t>(std::min(u, 2e9));  // centres lie above the origin
    }
    hi0 = std::max(hi0, c[0]);
    hi1 = std::max(hi1, c[1]);
    hi2 = std::max(hi2, c[2]);
  }
  const double cells = (hi0 + 1.0) * (hi1 + 1.0) * (hi2 + 1.0);  // double: no overflow
  dense_ = cells <= static_cast<double>(kDenseFactor * std::max<int64_t>(np, 1));
  uint32_t m = 1;
  if (dense_) {
    n_cell_[0] = hi0 + 1;
    n_cell_[1] = hi1 + 1;
    n_cell_[2] = hi2 + 1;
    m = static_cast<uint32_t>(cells);
  } else {
    while (m < 2u * static_cast<uint32_t>(std::max(np, 1))) m <<= 1;
    mask_ = m - 1;
  }
  sort_into_buckets(m);
}

void ContactDetector::sort_into_buckets(uint32_t m) {
  const int32_t np = static_cast<int32_t>(part_.size());
#pragma omp parallel for schedule(static) if(np >= kParallelMinCheap)
  for (int32_t i = 0; i < np; ++i)
    bucket_of_[i] = bucket_index(cell_xyz_[3 * i], cell_xyz_[3 * i + 1], cell_xyz_[3 * i + 2]);
  // Counting sort, stable: items of a bucket stay in increasing participant order.
  bucket_off_.assign(static_cast<size_t>(m) + 1, 0);
  for (int32_t i = 0; i < np; ++i) ++bucket_off_[bucket_of_[i] + 1];
  for (uint32_t k = 0; k < m; ++k) bucket_off_[k + 1] += bucket_off_[k];
  bucket_item_.resize(np);
  count_.assign(bucket_off_.begin(), bucket_off_.end() - 1);  // fill cursors (reused below)
  for (int32_t i = 0; i < np; ++i) bucket_item_[count_[bucket_of_[i]]++] = i;
  sbox_.resize(6 * static_cast<size_t>(np));
  scell_.resize(3 * static_cast<size_t>(np));
#pragma omp parallel for schedule(static) if(np >= kParallelMinCheap)
  for (int32_t s = 0; s < np; ++s) {
    const int32_t i = bucket_item_[s];
    std::copy_n(&box_[6 * i], 6, &sbox_[6 * s]);
    std::copy_n(&cell_xyz_[3 * i], 3, &scell_[3 * s]);
  }
}

// Candidates j > i of participant i in the 27 cells around its own; writes the partner tet
// ids to out (if not null) and returns their number. Each partner lies in exactly one cell and
// only items whose cell equals the visited cell are taken, so hash collisions add no
// duplicates.
int32_t ContactDetector::scan(int32_t i, std::span<const uint8_t> joint_intact,
                              int32_t* out) const {
  const int32_t* c = &cell_xyz_[3 * i];
  const double* bi = &box_[6 * i];
  const int32_t ti = part_[i];
  int32_t n = 0;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int32_t cx = c[0] + dx, cy = c[1] + dy, cz = c[2] + dz;
        const uint32_t h = bucket_index(cx, cy, cz);
        if (h == UINT32_MAX) continue;
        for (int32_t s = bucket_off_[h]; s < bucket_off_[h + 1]; ++s) {
          const int32_t j = bucket_item_[s];
          if (j <= i) continue;
          const int32_t* cj = &scell_[3 * s];
          if (cj[0] != cx || cj[1] != cy || cj[2] != cz) continue;
          if (!boxes_overlap(bi, &sbox_[6 * s])) continue;
          if (excluded(ti, part_[j], joint_intact)) continue;
          if (out) out[n] = part_[j];
          ++n;
        }
      }
  return n;
}

void ContactDetector::detect(std::span<const double> x, std::span<const uint8_t> participant,
                             std::span<const uint8_t> joint_intact) {
  check_sizes(x, participant, joint_intact);
  part_.clear();
  for (int32_t t = 0; t < n_tets_; ++t)
    if (participant[t]) part_.push_back(t);
  const int32_t np = static_cast<int32_t>(part_.size());
  x_last_.assign(x.begin(), x.end());
  forced_ = false;
  max_disp_ = 0.0;
  ++detections_;
  pairs_.clear();
  if (np < 2) return;
  build_boxes(x);
  bucket();
  count_.assign(static_cast<size_t>(np) + 1, 0);
  // Visit in bucket order (spatially coherent in dense mode); results are stored by i.
#pragma omp parallel for schedule(dynamic, 256) if(np >= kParallelMinScan)
  for (int32_t s = 0; s < np; ++s) {
    const int32_t i = bucket_item_[s];
    count_[i + 1] = scan(i, joint_intact, nullptr);
  }
  for (int32_t i = 0; i < np; ++i) count_[i + 1] += count_[i];
  std::vector<int32_t>& partner = bucket_of_reuse_;
  partner.resize(count_[np]);
#pragma omp parallel for schedule(dynamic, 256) if(np >= kParallelMinScan)
  for (int32_t s = 0; s < np; ++s) {
    const int32_t i = bucket_item_[s];
    int32_t* seg = partner.data() + count_[i];
    const int32_t n = scan(i, joint_intact, seg);
    std::sort(seg, seg + n);
  }
  pairs_.resize(2 * static_cast<size_t>(count_[np]));
#pragma omp parallel for schedule(static) if(np >= kParallelMinCheap)
  for (int32_t i = 0; i < np; ++i)
    for (int32_t s = count_[i]; s < count_[i + 1]; ++s) {
      pairs_[2 * s] = part_[i];
      pairs_[2 * s + 1] = partner[s];
    }
}

void free_face_participants(int32_t n_tets, std::span<const int32_t> face_tet,
                            std::span<const int32_t> joint_tets,
                            std::span<const uint8_t> joint_intact,
                            std::span<const uint8_t> removed, std::vector<uint8_t>& participant) {
  participant.assign(n_tets, 0);
  for (int32_t t : face_tet) participant.at(t) = 1;
  const size_t nj = joint_tets.size() / 2;
  // A joint whose partner tet was removed leaves a free face as well.
  const auto gone = [&](int32_t t) { return !removed.empty() && removed[t]; };
  for (size_t j = 0; j < nj; ++j)
    if (joint_intact.empty() || !joint_intact[j] || gone(joint_tets[2 * j]) ||
        gone(joint_tets[2 * j + 1])) {
      participant.at(joint_tets[2 * j]) = 1;
      participant.at(joint_tets[2 * j + 1]) = 1;
    }
  if (!removed.empty())
    for (int32_t t = 0; t < n_tets; ++t)
      if (removed[t]) participant[t] = 0;
}

void add_zone_participants(std::span<const uint8_t> tet_zone, uint8_t zone,
                           std::span<const uint8_t> removed, std::vector<uint8_t>& participant) {
  if (participant.size() != tet_zone.size() || (!removed.empty() && removed.size() != tet_zone.size()))
    throw common::InternalError("add_zone_participants: tet_zone, removed and participant must be T long");
  for (size_t t = 0; t < tet_zone.size(); ++t)
    if (tet_zone[t] == zone && (removed.empty() || !removed[t])) participant[t] = 1;
}

}  // namespace jetgroove::fdem
