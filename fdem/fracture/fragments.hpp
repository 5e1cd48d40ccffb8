// Fragments: connected components of tetrahedra over unbroken joints (and shared nodes, which
// tie the continuum zone together), by union-find with path compression. Labels are the
// smallest tet id of each component, so they do not depend on the order of evaluation.
#pragma once
#include <cstdint>
#include <span>
#include <vector>

namespace jetgroove::fdem {

struct Fragment {
  int32_t label = -1;          // smallest tet id of the component
  int32_t tets = 0;            // number of tets
  double volume = 0.0;         // reference volume [m3]
  double centroid[3] = {0, 0, 0};  // volume-weighted mean of current tet centroids [m]
  double max_displacement = 0.0;   // largest |x - x0| of its nodes [m]
  bool fixed = false;          // some node is in the fixed node set
  bool wetted = false;         // some tet carries a wetted face
};

class Fragments {
public:
  // tet_nodes: [4T]; n_nodes: N; joint_tets: [2J] (copied).
  Fragments(std::span<const int32_t> tet_nodes, int32_t n_nodes, std::span<const int32_t> joint_tets);

  // Recomputes the components (call after joints broke or tets were removed). joint_intact:
  // [J] 1 = unbroken (empty = all broken); removed: [T] 1 = tet removed (empty = none);
  // removed tets get label -1. Linear in T + J + N, allocation-free.
  void refresh(std::span<const uint8_t> joint_intact, std::span<const uint8_t> removed);

  // Component table, ordered by label. tet_volume: [T] [m3]; node_fixed: [N] nonzero = fixed;
  // tet_wetted: [T] 1 = has a wetted face (empty = none); x, x0: [3N] current and reference
  // positions [m] (both empty = skip centroid and displacement).
  void summarize(std::span<const double> tet_volume, std::span<const uint8_t> node_fixed,
                 std::span<const uint8_t> tet_wetted, std::span<const double> x,
                 std::span<const double> x0);

  const std::vector<int32_t>& label() const { return label_; }  // [T]
  const std::vector<Fragment>& fragments() const { return frag_; }
  // Row of fragments() holding tet t (after summarize), -1 if removed.
  int32_t fragment_of(int32_t t) const { return comp_[t]; }
  int32_t count() const { return count_; }  // components among the tets not removed

private:
  int32_t find(int32_t t);
  void unite(int32_t a, int32_t b);

  std::vector<int32_t> tet_nodes_, joint_tets_;
  int32_t n_nodes_, n_tets_;
  std::vector<int32_t> parent_, label_, node_first_, comp_;
  std::vector<Fragment> frag_;
  int32_t count_ = 0;
};

}  // namespace jetgroove::fdem
