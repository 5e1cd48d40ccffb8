// Union-find fragments (see fragments.hpp).
#include "fdem/fracture/fragments.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "common/error.hpp"

namespace jetgroove::fdem {

Fragments::Fragments(std::span<const int32_t> tet_nodes, int32_t n_nodes,
                     std::span<const int32_t> joint_tets)
    : tet_nodes_(tet_nodes.begin(), tet_nodes.end()),
      joint_tets_(joint_tets.begin(), joint_tets.end()),
      n_nodes_(n_nodes),
      n_tets_(static_cast<int32_t>(tet_nodes.size() / 4)) {
  for (int32_t id : tet_nodes_)
    if (id < 0 || id >= n_nodes)
      throw common::ConfigError("Fragments: tet node id " + std::to_string(id) + " outside [0, " +
                                std::to_string(n_nodes) + ")");
  for (int32_t t : joint_tets_)
    if (t < 0 || t >= n_tets_)
      throw common::ConfigError("Fragments: joint tet id " + std::to_string(t) + " outside [0, " +
                                std::to_string(n_tets_) + ")");
  parent_.resize(n_tets_);
  label_.resize(n_tets_);
  comp_.resize(n_tets_);
  node_first_.resize(n_nodes_);
  frag_.reserve(n_tets_);
}

int32_t Fragments::find(int32_t t) {
  while (parent_[t] != t) {
    parent_[t] = parent_[parent_[t]];  // path halving
    t = parent_[t];
  }
  return t;
}

// The smaller root becomes the parent, so every root is the smallest id of its set.
void Fragments::unite(int32_t a, int32_t b) {
  a = find(a);
  b = find(b);
  if (a == b) return;
  if (a < b)
    parent_[b] = a;
  else
    parent_[a] = b;
}

void Fragments::refresh(std::span<const uint8_t> joint_intact, std::span<const uint8_t> removed) {
  const auto gone = [&](int32_t t) { return !removed.empty() && removed[t]; };
  for (int32_t t = 0; t < n_tets_; ++t) parent_[t] = t;
  std::fill(node_first_.begin(), node_first_.end(), -1);
  for (int32_t t = 0; t < n_tets_; ++t) {
    if (gone(t)) continue;
    for (int c = 0; c < 4; ++c) {
      int32_t& first = node_first_[tet_nodes_[4 * t + c]];
      if (first < 0)
        first = t;
      else
        unite(first, t);
    }
  }
  const int32_t nj = static_cast<int32_t>(joint_tets_.size() / 2);
  if (!joint_intact.empty())
    for (int32_t j = 0; j < nj; ++j) {
      const int32_t a = joint_tets_[2 * j], b = joint_tets_[2 * j + 1];
      if (joint_intact[j] && !gone(a) && !gone(b)) unite(a, b);
    }
  count_ = 0;
  for (int32_t t = 0; t < n_tets_; ++t) {
    label_[t] = gone(t) ? -1 : find(t);
    if (label_[t] == t) ++count_;
  }
}

void Fragments::summarize(std::span<const double> tet_volume, std::span<const uint8_t> node_fixed,
                          std::span<const uint8_t> tet_wetted, std::span<const double> x,
                          std::span<const double> x0) {
  if (tet_volume.size() != static_cast<size_t>(n_tets_) ||
      node_fixed.size() != static_cast<size_t>(n_nodes_) ||
      (!tet_wetted.empty() && tet_wetted.size() != static_cast<size_t>(n_tets_)) ||
      x.size() != x0.size() || (!x.empty() && x.size() != 3 * static_cast<size_t>(n_nodes_)))
    throw common::InternalError("Fragments::summarize: array sizes do not match T and N");
  frag_.clear();
  for (int32_t t = 0; t < n_tets_; ++t) {  // roots come first in increasing order
    if (label_[t] == t) {
      comp_[t] = static_cast<int32_t>(frag_.size());
      frag_.push_back(Fragment{});
      frag_.back().label = t;
    } else {
      comp_[t] = label_[t] < 0 ? -1 : comp_[label_[t]];
    }
  }
  for (int32_t t = 0; t < n_tets_; ++t) {
    if (comp_[t] < 0) continue;
    Fragment& f = frag_[comp_[t]];
    ++f.tets;
    f.volume += tet_volume[t];
    if (!tet_wetted.empty() && tet_wetted[t]) f.wetted = true;
    for (int c = 0; c < 4; ++c) {
      const int32_t n = tet_nodes_[4 * t + c];
      if (node_fixed[n]) f.fixed = true;
      if (x.empty()) continue;
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        f.centroid[k] += 0.25 * tet_volume[t] * x[3 * n + k];
        d2 += (x[3 * n + k] - x0[3 * n + k]) * (x[3 * n + k] - x0[3 * n + k]);
      }
      f.max_displacement = std::max(f.max_displacement, std::sqrt(d2));
    }
  }
  for (Fragment& f : frag_)
    for (double& c : f.centroid) c = f.volume > 0.0 ? c / f.volume : 0.0;
}

}  // namespace jetgroove::fdem
