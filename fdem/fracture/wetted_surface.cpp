// Wetted-surface bookkeeping (see wetted_surface.hpp and docs/fdem.md).
#include "fdem/fracture/wetted_surface.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "common/error.hpp"
#include "fdem/fracture/parallel.hpp"

namespace jetgroove::fdem {
namespace {

void add_face(SurfaceFaces& s, int32_t a, int32_t b, int32_t c, int32_t tet, int32_t joint) {
  s.nodes.insert(s.nodes.end(), {a, b, c});
  s.tet.push_back(tet);
  s.joint.push_back(joint);
}

// Faces sharing an edge of the reference mesh, as CSR lists (built once).
void build_adjacency(SurfaceFaces& s, std::span<const int32_t> origin) {
  const int32_t nf = s.count();
  std::vector<std::pair<uint64_t, int32_t>> edges;
  edges.reserve(3 * static_cast<size_t>(nf));
  for (int32_t f = 0; f < nf; ++f)
    for (int e = 0; e < 3; ++e) {
      int32_t a = s.nodes[3 * f + e], b = s.nodes[3 * f + (e + 1) % 3];
      if (!origin.empty()) {
        a = origin[a];
        b = origin[b];
      }
      if (a > b) std::swap(a, b);
      edges.push_back({(uint64_t(uint32_t(a)) << 32) | uint32_t(b), f});
    }
  std::sort(edges.begin(), edges.end());
  std::vector<std::pair<int32_t, int32_t>> links;
  for (size_t i = 0; i < edges.size();) {
    size_t k = i;
    while (k < edges.size() && edges[k].first == edges[i].first) ++k;
    for (size_t p = i; p < k; ++p)
      for (size_t q = i; q < k; ++q)
        if (edges[p].second != edges[q].second) links.push_back({edges[p].second, edges[q].second});
    i = k;
  }
  std::sort(links.begin(), links.end());
  links.erase(std::unique(links.begin(), links.end()), links.end());
  s.adj_off.assign(static_cast<size_t>(nf) + 1, 0);
  s.adj.resize(links.size());
  for (size_t i = 0; i < links.size(); ++i) {
    ++s.adj_off[links[i].first + 1];
    s.adj[i] = links[i].second;
  }
  for (int32_t f = 0; f < nf; ++f) s.adj_off[f + 1] += s.adj_off[f];
}

}  // namespace

SurfaceFaces build_surface_faces(std::span<const int32_t> face_nodes,
                                 std::span<const int32_t> face_tet,
                                 std::span<const int32_t> joint_nodes,
                                 std::span<const int32_t> joint_tets,
                                 std::span<const int32_t> node_origin) {
  if (face_nodes.size() != 3 * face_tet.size() || joint_nodes.size() != 3 * joint_tets.size())
    throw common::ConfigError("build_surface_faces: expected face_nodes 3F, face_tet F, "
                              "joint_nodes 6J and joint_tets 2J ids");
  SurfaceFaces s;
  s.n_boundary = static_cast<int32_t>(face_tet.size());
  for (int32_t f = 0; f < s.n_boundary; ++f)
    add_face(s, face_nodes[3 * f], face_nodes[3 * f + 1], face_nodes[3 * f + 2], face_tet[f], -1);
  const int32_t nj = static_cast<int32_t>(joint_tets.size() / 2);
  for (int32_t j = 0; j < nj; ++j) {
    const int32_t* n = &joint_nodes[6 * j];
    add_face(s, n[0], n[1], n[2], joint_tets[2 * j], j);          // outward from A
    add_face(s, n[3], n[5], n[4], joint_tets[2 * j + 1], j);      // reversed: outward from B
  }
  for (int32_t id : s.nodes)
    if (id < 0 || (!node_origin.empty() && static_cast<size_t>(id) >= node_origin.size()))
      throw common::ConfigError("build_surface_faces: node id " + std::to_string(id) +
                                " outside node_origin");
  build_adjacency(s, node_origin);
  return s;
}

WettedSurface::WettedSurface(SurfaceFaces faces, int32_t n_tets, double aperture_threshold)
    : f_(std::move(faces)), threshold_(aperture_threshold) {
  const int32_t nf = f_.count();
  wet_.assign(nf, 0);
  broken_.assign((nf - f_.n_boundary) / 2, 0);
  removed_.assign(n_tets, 0);
  flooded_.assign(n_tets, 0);
  tet_face_off_.assign(static_cast<size_t>(n_tets) + 1, 0);
  for (int32_t t : f_.tet) {
    if (t < 0 || t >= n_tets)
      throw common::ConfigError("WettedSurface: face tet " + std::to_string(t) + " outside [0, " +
                                std::to_string(n_tets) + ")");
    ++tet_face_off_[t + 1];
  }
  for (int32_t t = 0; t < n_tets; ++t) tet_face_off_[t + 1] += tet_face_off_[t];
  tet_face_.resize(nf);
  std::vector<int32_t> cur(tet_face_off_.begin(), tet_face_off_.end() - 1);
  for (int32_t f = 0; f < nf; ++f) tet_face_[cur[f_.tet[f]]++] = f;
  queue_.reserve(nf);
  void_queue_.reserve(n_tets);
}

// The face on the other side of a joint face.
static inline int32_t partner_face(const SurfaceFaces& s, int32_t face) {
  return s.n_boundary + ((face - s.n_boundary) ^ 1);
}

bool WettedSurface::eligible(int32_t face, std::span<const double> aperture) const {
  const int32_t j = f_.joint[face];
  if (j < 0 || removed_[f_.tet[face]]) return false;
  if (removed_[f_.tet[partner_face(f_, face)]]) return true;  // uncovered by a removal
  if (!broken_[j]) return false;
  return threshold_ <= 0.0 || (!aperture.empty() && aperture[j] > threshold_);
}

bool WettedSurface::blocked(int32_t face) const {
  const int32_t j = f_.joint[face];
  return j >= 0 && broken_[j] && threshold_ > 0.0 && !removed_[f_.tet[face]];
}

bool WettedSurface::near_wet(int32_t face) const {
  for (int32_t k = f_.adj_off[face]; k < f_.adj_off[face + 1]; ++k)
    if (wet_[f_.adj[k]]) return true;
  return false;
}

void WettedSurface::wet(int32_t face) {
  if (wet_[face]) return;
  wet_[face] = 1;
  ++wetted_now_;
  queue_.push_back(face);
}

void WettedSurface::admit(int32_t face) {
  const int32_t j = f_.joint[face];
  // At once: filling off, a void wall, or a crack already filled (a face blocked since).
  if (!filling_ || removed_[f_.tet[partner_face(f_, face)]] || fill_[j] >= 1.0) {
    wet(face);
    return;
  }
  if (reached_[j]) return;
  reached_[j] = 1;
  filling_list_.push_back(j);
}

void WettedSurface::enable_filling() {
  filling_ = true;
  reached_.assign(broken_.size(), 0);
  fill_.assign(broken_.size(), 0.0);
}

int32_t WettedSurface::advance_filling(std::span<const double> dfill, std::span<const double> aperture) {
  if (dfill.size() != filling_list_.size())
    throw common::InternalError("WettedSurface::advance_filling: one increment per filling joint expected");
  wetted_now_ = 0;
  size_t keep = 0;
  for (size_t k = 0; k < filling_list_.size(); ++k) {
    const int32_t j = filling_list_[k];
    fill_[j] += dfill[k];
    if (fill_[j] < 1.0) {
      filling_list_[keep++] = j;
      continue;
    }
    for (int s = 0; s < 2; ++s) {
      const int32_t g = f_.joint_face(j, s);
      if (wet_[g]) continue;
      if (eligible(g, aperture))
        wet(g);
      else if (blocked(g))
        pending_.push_back(g);
    }
  }
  filling_list_.resize(keep);
  drain(aperture);
  return wetted_now_;
}

WettedSurface::State WettedSurface::state() const {
  return {wet_, broken_, removed_, flooded_, reached_, pending_, filling_list_, fill_};
}

void WettedSurface::set_state(State s, const std::string& where) {
  const bool fits = s.wet.size() == wet_.size() && s.broken.size() == broken_.size() &&
                    s.removed.size() == removed_.size() && s.flooded.size() == flooded_.size() &&
                    s.reached.size() == reached_.size() && s.fill.size() == fill_.size();
  if (!fits)
    throw common::IoError(where + ": wetted-surface state does not fit the model (array sizes)");
  for (int32_t j : s.filling)
    if (j < 0 || static_cast<size_t>(j) >= broken_.size())
      throw common::IoError(where + ": filling joint " + std::to_string(j) + " outside the model");
  for (int32_t g : s.pending)
    if (g < 0 || g >= f_.count())
      throw common::IoError(where + ": pending face " + std::to_string(g) + " outside the model");
  wet_ = std::move(s.wet);
  broken_ = std::move(s.broken);
  removed_ = std::move(s.removed);
  flooded_ = std::move(s.flooded);
  reached_ = std::move(s.reached);
  pending_ = std::move(s.pending);
  filling_list_ = std::move(s.filling);
  fill_ = std::move(s.fill);
}

void WettedSurface::flood(int32_t tet) {
  if (flooded_[tet]) return;
  flooded_[tet] = 1;
  void_queue_.push_back(tet);
}

// BFS over faces (across shared edges) and over removed tets (voids, across joints).
void WettedSurface::drain(std::span<const double> aperture) {
  while (!queue_.empty() || !void_queue_.empty()) {
    if (!void_queue_.empty()) {
      const int32_t t = void_queue_.back();
      void_queue_.pop_back();
      for (int32_t k = tet_face_off_[t]; k < tet_face_off_[t + 1]; ++k) {
        const int32_t face = tet_face_[k];
        if (f_.joint[face] < 0) continue;
        const int32_t other = partner_face(f_, face);
        if (removed_[f_.tet[other]])
          flood(f_.tet[other]);
        else
          wet(other);
      }
      continue;
    }
    const int32_t face = queue_.back();
    queue_.pop_back();
    if (f_.joint[face] >= 0 && removed_[f_.tet[partner_face(f_, face)]])
      flood(f_.tet[partner_face(f_, face)]);
    for (int32_t k = f_.adj_off[face]; k < f_.adj_off[face + 1]; ++k) {
      const int32_t g = f_.adj[k];
      if (wet_[g]) continue;
      if (eligible(g, aperture))
        admit(g);
      else if (blocked(g))
        pending_.push_back(g);
    }
  }
}

void WettedSurface::seed(std::span<const int32_t> faces) {
  for (int32_t face : faces) {
    if (face < 0 || face >= f_.count())
      throw common::ConfigError("WettedSurface::seed: face " + std::to_string(face) +
                                " outside [0, " + std::to_string(f_.count()) + ")");
    wet(face);
  }
  drain({});
}

int32_t WettedSurface::update(std::span<const int32_t> newly_broken,
                              std::span<const int32_t> newly_removed,
                              std::span<const double> aperture) {
  if (threshold_ > 0.0 && aperture.size() != broken_.size())
    throw common::InternalError("WettedSurface::update: aperture must hold J values");
  wetted_now_ = 0;
  for (int32_t j : newly_broken) broken_.at(j) = 1;
  for (int32_t t : newly_removed) removed_.at(t) = 1;
  for (int32_t t : newly_removed)  // a tet the water touched leaves a flooded void
    for (int32_t k = tet_face_off_[t]; k < tet_face_off_[t + 1]; ++k)
      if (wet_[tet_face_[k]]) flood(t);
  const auto try_face = [&](int32_t g) {
    if (wet_[g] || !near_wet(g)) return;
    if (eligible(g, aperture))
      admit(g);
    else if (blocked(g))
      pending_.push_back(g);
  };
  for (int32_t j : newly_broken)
    for (int s = 0; s < 2; ++s) try_face(f_.joint_face(j, s));
  for (int32_t t : newly_removed)
    for (int32_t k = tet_face_off_[t]; k < tet_face_off_[t + 1]; ++k)
      if (f_.joint[tet_face_[k]] >= 0) try_face(partner_face(f_, tet_face_[k]));
  // Faces reached earlier but closed: retry with the current openings.
  size_t keep = 0;
  for (size_t i = 0; i < pending_.size(); ++i) {
    const int32_t g = pending_[i];
    if (wet_[g]) continue;
    if (eligible(g, aperture))
      admit(g);
    else if (blocked(g) && std::find(pending_.begin(), pending_.begin() + keep, g) ==
                               pending_.begin() + keep)
      pending_[keep++] = g;
  }
  pending_.resize(keep);
  drain(aperture);
  return wetted_now_;
}

void WettedSurface::active_wetted_faces(std::vector<int32_t>& out) const {
  out.clear();
  for (int32_t f = 0; f < f_.count(); ++f)
    if (wet_[f] && active(f)) out.push_back(f);
}

void WettedSurface::wetted_tets(std::vector<uint8_t>& out) const {
  out.assign(removed_.size(), 0);
  for (int32_t f = 0; f < f_.count(); ++f)
    if (wet_[f] && active(f)) out[f_.tet[f]] = 1;
}

JointReach reachable_joints(SurfaceFaces faces, int32_t n_tets, std::span<const int32_t> seeds,
                            std::span<const int32_t> joints, std::span<const double> x0) {
  WettedSurface w(std::move(faces), n_tets, 0.0);
  w.seed(seeds);
  w.update(joints, {}, {});
  const SurfaceFaces& f = w.faces();
  const auto z = [&](int32_t face, int c) { return x0[3 * static_cast<size_t>(f.nodes[3 * face + c]) + 2]; };
  double top = -std::numeric_limits<double>::infinity(), low = std::numeric_limits<double>::infinity();
  for (int32_t face : seeds)
    for (int c = 0; c < 3; ++c) top = std::max(top, z(face, c));
  JointReach r;
  for (int32_t j = 0; j < (f.count() - f.n_boundary) / 2; ++j) {
    const int32_t face = f.joint_face(j, 0);
    if (!w.wetted()[face]) continue;
    ++r.joints;
    for (int c = 0; c < 3; ++c) low = std::min(low, z(face, c));
  }
  if (r.joints > 0) r.depth = top - low;
  return r;
}

double joint_aperture(const int32_t* n, const double* x) {
  const double* a = &x[3 * n[0]];
  const double* b = &x[3 * n[1]];
  const double* c = &x[3 * n[2]];
  const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double nrm[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
                         e1[0] * e2[1] - e1[1] * e2[0]};
  const double len = std::sqrt(nrm[0] * nrm[0] + nrm[1] * nrm[1] + nrm[2] * nrm[2]);
  double gap = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) gap += (x[3 * n[3 + i] + k] - x[3 * n[i] + k]) * nrm[k];
  return len > 0.0 ? gap / (3.0 * len) : 0.0;
}

void joint_apertures(std::span<const int32_t> joint_nodes, std::span<const double> x,
                     std::span<double> aperture) {
  const int32_t nj = static_cast<int32_t>(joint_nodes.size() / 6);
  if (aperture.size() != static_cast<size_t>(nj))
    throw common::InternalError("joint_apertures: aperture must hold J values");
#pragma omp parallel for schedule(static) if(nj >= kParallelMinCheap)
  for (int32_t j = 0; j < nj; ++j) aperture[j] = joint_aperture(&joint_nodes[6 * j], x.data());
}

namespace {
constexpr double kQuad[3][3] = {{2.0 / 3.0, 1.0 / 6.0, 1.0 / 6.0},
                                {1.0 / 6.0, 2.0 / 3.0, 1.0 / 6.0},
                                {1.0 / 6.0, 1.0 / 6.0, 2.0 / 3.0}};
}  // namespace

void face_quadrature_points(const SurfaceFaces& s, std::span<const int32_t> faces,
                            std::span<const double> x, std::span<double> xq) {
  const int32_t n = static_cast<int32_t>(faces.size());
  if (xq.size() != 9 * faces.size())
    throw common::InternalError("face_quadrature_points: xq must hold 9 values per face");
#pragma omp parallel for schedule(static) if(n >= kParallelMinCheap)
  for (int32_t i = 0; i < n; ++i) {
    const int32_t* v = &s.nodes[3 * faces[i]];
    for (int q = 0; q < 3; ++q)
      for (int k = 0; k < 3; ++k)
        xq[9 * i + 3 * q + k] = kQuad[q][0] * x[3 * v[0] + k] + kQuad[q][1] * x[3 * v[1] + k] +
                                kQuad[q][2] * x[3 * v[2] + k];
  }
}

void face_pressure_forces(const SurfaceFaces& s, std::span<const int32_t> faces,
                          std::span<const double> x, std::span<const double> p,
                          std::span<double> f) {
  const int32_t n = static_cast<int32_t>(faces.size());
  if (p.size() != 3 * faces.size() || f.size() != 9 * faces.size())
    throw common::InternalError("face_pressure_forces: p must hold 3 and f 9 values per face");
#pragma omp parallel for schedule(static) if(n >= kParallelMinCheap)
  for (int32_t i = 0; i < n; ++i) {
    const int32_t* v = &s.nodes[3 * faces[i]];
    const double* a = &x[3 * v[0]];
    const double* b = &x[3 * v[1]];
    const double* c = &x[3 * v[2]];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
    const double e2[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
    // Half the cross product is the area vector A n.
    const double an[3] = {0.5 * (e1[1] * e2[2] - e1[2] * e2[1]),
                          0.5 * (e1[2] * e2[0] - e1[0] * e2[2]),
                          0.5 * (e1[0] * e2[1] - e1[1] * e2[0])};
    for (int node = 0; node < 3; ++node) {
      double w = 0.0;  // sum over points of p * shape function * weight 1/3
      for (int q = 0; q < 3; ++q) w += p[3 * i + q] * kQuad[q][node] / 3.0;
      for (int k = 0; k < 3; ++k) f[9 * i + 3 * node + k] = -w * an[k];
    }
  }
}

}  // namespace jetgroove::fdem
