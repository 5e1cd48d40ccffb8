// Builds the FDEM node/joint/face topology from a conforming mesh (see topology.hpp).
#include "fdem/topology.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "common/error.hpp"
#include "common/log.hpp"

namespace jetgroove::fdem {

namespace {

struct FaceKey {
  std::array<int32_t, 3> sorted;  // mesh node ids, ascending
  int32_t owner;                  // 4 * tet + local face
  bool operator<(const FaceKey& o) const {
    return sorted != o.sorted ? sorted < o.sorted : owner < o.owner;
  }
};

// Assigns FDEM node ids: each fracturable tet gets 4 fresh ids, continuum tets share one id
// per mesh node. Ids follow tet order, which keeps a tet's nodes close in memory.
void assign_nodes(const TetMesh& m, Topology& t) {
  std::vector<int32_t> shared(m.node_count(), -1);
  t.tet_nodes.resize(m.tets.size());
  int32_t next = 0;
  for (int32_t e = 0; e < m.tet_count(); ++e) {
    for (int c = 0; c < 4; ++c) {
      const int32_t mn = m.tets[4 * e + c];
      int32_t id;
      if (t.tet_zone[e] == static_cast<uint8_t>(Zone::Fracturable)) {
        id = next++;
        t.node_origin.push_back(mn);
      } else {
        if (shared[mn] < 0) {
          shared[mn] = next++;
          t.node_origin.push_back(mn);
        }
        id = shared[mn];
      }
      t.tet_nodes[4 * e + c] = id;
    }
  }
  t.n_nodes = next;
  t.x0.resize(3 * static_cast<size_t>(next));
  for (int32_t i = 0; i < next; ++i)
    for (int k = 0; k < 3; ++k) t.x0[3 * i + k] = m.x[3 * t.node_origin[i] + k];
}

// FDEM node of tet e that copies mesh node mn.
int32_t corner_node(const TetMesh& m, const Topology& t, int32_t e, int32_t mn) {
  for (int c = 0; c < 4; ++c)
    if (m.tets[4 * e + c] == mn) return t.tet_nodes[4 * e + c];
  throw common::InternalError("fdem topology: face node not found in its neighbour tet");
}

void add_face_pair(const TetMesh& m, Topology& t, int32_t owner_a, int32_t owner_b) {
  const int32_t ea = owner_a / 4, fa = owner_a % 4, eb = owner_b / 4;
  const bool cont_a = t.tet_zone[ea] == static_cast<uint8_t>(Zone::Continuum);
  const bool cont_b = t.tet_zone[eb] == static_cast<uint8_t>(Zone::Continuum);
  if (cont_a && cont_b) return;  // continuum interior: shared nodes, no joint
  for (int i = 0; i < 3; ++i) t.joint_nodes.push_back(t.tet_nodes[4 * ea + kTetFaces[fa][i]]);
  for (int i = 0; i < 3; ++i)
    t.joint_nodes.push_back(corner_node(m, t, eb, m.tets[4 * ea + kTetFaces[fa][i]]));
  t.joint_tets.push_back(ea);
  t.joint_tets.push_back(eb);
}

void build_faces(const TetMesh& m, Topology& t) {
  std::vector<FaceKey> keys(4 * static_cast<size_t>(m.tet_count()));
  for (int32_t e = 0; e < m.tet_count(); ++e)
    for (int f = 0; f < 4; ++f) {
      FaceKey& k = keys[4 * e + f];
      for (int i = 0; i < 3; ++i) k.sorted[i] = m.tets[4 * e + kTetFaces[f][i]];
      std::sort(k.sorted.begin(), k.sorted.end());
      k.owner = 4 * e + f;
    }
  std::sort(keys.begin(), keys.end());
  // Joints and faces in the order of their first tet, so their force slots lie near the
  // slots of the tets (and nodes) they touch: the gather then streams through memory.
  std::vector<std::pair<int32_t, int32_t>> pairs;  // (owner A, owner B), owner = 4 tet + face
  std::vector<int32_t> single;
  for (size_t i = 0; i < keys.size();) {
    size_t j = i + 1;
    while (j < keys.size() && keys[j].sorted == keys[i].sorted) ++j;
    if (j - i > 2)
      throw common::IoError("fdem topology: a face is shared by more than two tetrahedra "
                            "(non-manifold mesh)");
    if (j - i == 2)
      pairs.emplace_back(keys[i].owner, keys[i + 1].owner);
    else
      single.push_back(keys[i].owner);
    i = j;
  }
  std::sort(pairs.begin(), pairs.end());
  std::sort(single.begin(), single.end());
  for (const auto& p : pairs) add_face_pair(m, t, p.first, p.second);
  for (int32_t o : single) {
    const int32_t e = o / 4, f = o % 4;
    for (int c = 0; c < 3; ++c) t.face_nodes.push_back(t.tet_nodes[4 * e + kTetFaces[f][c]]);
    t.face_tet.push_back(e);
  }
}

// CSR of node -> slot for `nodes` (slot s has node nodes[s]); slots ascending per node.
Incidence make_incidence(int32_t n_nodes, const std::vector<int32_t>& nodes) {
  Incidence inc;
  inc.offset.assign(n_nodes + 1, 0);
  for (int32_t n : nodes) ++inc.offset[n + 1];
  for (int32_t i = 0; i < n_nodes; ++i) inc.offset[i + 1] += inc.offset[i];
  inc.slot.resize(nodes.size());
  std::vector<int32_t> fill(inc.offset.begin(), inc.offset.end() - 1);
  for (size_t s = 0; s < nodes.size(); ++s) inc.slot[fill[nodes[s]]++] = static_cast<int32_t>(s);
  return inc;
}

}  // namespace

Topology build_topology(const TetMesh& m, const std::vector<uint8_t>& tet_zone) {
  Topology t;
  if (!tet_zone.empty() && tet_zone.size() != static_cast<size_t>(m.tet_count()))
    throw common::InternalError("fdem topology: tet_zone size differs from the tet count");
  t.tet_zone = tet_zone.empty() ? std::vector<uint8_t>(m.tet_count(), 0) : tet_zone;
  t.tet_tag = m.tet_tag.empty() ? std::vector<int32_t>(m.tet_count(), 0) : m.tet_tag;
  assign_nodes(m, t);
  build_faces(m, t);
  t.tet_inc = make_incidence(t.n_nodes, t.tet_nodes);
  t.joint_inc = make_incidence(t.n_nodes, t.joint_nodes);
  t.face_inc = make_incidence(t.n_nodes, t.face_nodes);
  common::log_info("fdem") << "topology: " << t.tet_count() << " tets, " << t.n_nodes
                           << " nodes, " << t.joint_count() << " joints, " << t.face_count()
                           << " boundary faces";
  return t;
}

std::vector<int32_t> faces_on_plane(const Topology& t, int axis, double value, double tol) {
  std::vector<int32_t> out;
  for (int32_t f = 0; f < t.face_count(); ++f) {
    bool on = true;
    for (int c = 0; c < 3 && on; ++c)
      on = std::abs(t.x0[3 * t.face_nodes[3 * f + c] + axis] - value) <= tol;
    if (on) out.push_back(f);
  }
  return out;
}

std::vector<int32_t> nodes_of_faces(const Topology& t, const std::vector<int32_t>& faces) {
  std::vector<int32_t> n;
  for (int32_t f : faces)
    for (int c = 0; c < 3; ++c) n.push_back(t.face_nodes[3 * f + c]);
  std::sort(n.begin(), n.end());
  n.erase(std::unique(n.begin(), n.end()), n.end());
  return n;
}

double tet_mean_edge(const Topology& t, int32_t e) {
  const int32_t* n = &t.tet_nodes[4 * e];
  double sum = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int b = a + 1; b < 4; ++b) {
      double d2 = 0.0;
      for (int k = 0; k < 3; ++k) {
        const double d = t.x0[3 * n[a] + k] - t.x0[3 * n[b] + k];
        d2 += d * d;
      }
      sum += std::sqrt(d2);
    }
  return sum / 6.0;
}

}  // namespace jetgroove::fdem
