// Test fixture: a box of nx x ny x nz cubes (edge h) split into 6 Kuhn tets each, fully
// fracturable (every tet owns its 4 nodes, a 6-node joint on every interior face), top at
// z = 0, laid out like the solver's Topology arrays.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <map>
#include <vector>

namespace jetgroove::fdem::testing {

struct BlockMesh {
  int nx, ny, nz;
  double h;
  std::vector<double> x0;            // [3N] [m]
  std::vector<int32_t> node_origin;  // [N] grid node
  std::vector<int32_t> tet_nodes;    // [4T]
  std::vector<int32_t> tet_cell;     // [T] cube index ix + nx (iy + ny iz), iz = 0 at the top
  std::vector<double> tet_volume;    // [T] [m3]
  std::vector<int32_t> joint_nodes;  // [6J]
  std::vector<int32_t> joint_tets;   // [2J]
  std::vector<int32_t> face_nodes;   // [3F] outward
  std::vector<int32_t> face_tet;     // [F]
  int32_t n_nodes() const { return static_cast<int32_t>(x0.size() / 3); }
  int32_t n_tets() const { return static_cast<int32_t>(tet_nodes.size() / 4); }
  int32_t n_joints() const { return static_cast<int32_t>(joint_tets.size() / 2); }
  std::array<int, 3> cell_of(int32_t t) const {
    const int c = tet_cell[t];
    return {c % nx, (c / nx) % ny, c / (nx * ny)};
  }
};

inline double signed_volume(const double* a, const double* b, const double* c, const double* d) {
  const double u[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]};
  const double v[3] = {c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  const double w[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
  return (u[0] * (v[1] * w[2] - v[2] * w[1]) - u[1] * (v[0] * w[2] - v[2] * w[0]) +
          u[2] * (v[0] * w[1] - v[1] * w[0])) /
         6.0;
}

inline BlockMesh make_block_mesh(int nx, int ny, int nz, double h) {
  BlockMesh m{nx, ny, nz, h, {}, {}, {}, {}, {}, {}, {}, {}, {}};
  const auto gid = [&](int i, int j, int k) { return i + (nx + 1) * (j + (ny + 1) * k); };
  const auto gpos = [&](int g, double* p) {
    const int i = g % (nx + 1), j = (g / (nx + 1)) % (ny + 1), k = g / ((nx + 1) * (ny + 1));
    p[0] = i * h;
    p[1] = j * h;
    p[2] = -k * h;  // layer k = 0 at the top
  };
  constexpr int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k}, g[4];
          g[0] = gid(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            g[s + 1] = gid(c[0], c[1], c[2]);
          }
          double q[4][3];
          for (int s = 0; s < 4; ++s) gpos(g[s], q[s]);
          if (signed_volume(q[0], q[1], q[2], q[3]) < 0) std::swap(g[2], g[3]);
          const int32_t t = m.n_tets();
          for (int s = 0; s < 4; ++s) {
            double r[3];
            gpos(g[s], r);
            m.x0.insert(m.x0.end(), r, r + 3);
            m.node_origin.push_back(g[s]);
            m.tet_nodes.push_back(4 * t + s);
          }
          m.tet_cell.push_back(i + nx * (j + ny * k));
          const double* x = &m.x0[12 * t];
          m.tet_volume.push_back(signed_volume(x, x + 3, x + 6, x + 9));
        }
  // Faces: outward local faces of a positively oriented tet, keyed by sorted grid nodes.
  constexpr int lf[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::map<std::array<int32_t, 3>, std::vector<std::pair<int32_t, int>>> faces;
  for (int32_t t = 0; t < m.n_tets(); ++t)
    for (int f = 0; f < 4; ++f) {
      std::array<int32_t, 3> key;
      for (int s = 0; s < 3; ++s) key[s] = m.node_origin[4 * t + lf[f][s]];
      std::sort(key.begin(), key.end());
      faces[key].push_back({t, f});
    }
  for (const auto& [key, users] : faces) {
    const auto [ta, fa] = users[0];
    if (users.size() == 1) {
      for (int s = 0; s < 3; ++s) m.face_nodes.push_back(4 * ta + lf[fa][s]);
      m.face_tet.push_back(ta);
      continue;
    }
    const int32_t tb = users[1].first;
    for (int s = 0; s < 3; ++s) m.joint_nodes.push_back(4 * ta + lf[fa][s]);
    for (int s = 0; s < 3; ++s) {
      const int32_t g = m.node_origin[4 * ta + lf[fa][s]];
      for (int c = 0; c < 4; ++c)
        if (m.node_origin[4 * tb + c] == g) m.joint_nodes.push_back(4 * tb + c);
    }
    m.joint_tets.push_back(ta);
    m.joint_tets.push_back(tb);
  }
  return m;
}

// Boundary faces whose nodes all lie at height z (within tol) [m].
inline std::vector<int32_t> faces_at_z(const BlockMesh& m, double z, double tol) {
  std::vector<int32_t> out;
  for (int32_t f = 0; f < static_cast<int32_t>(m.face_tet.size()); ++f) {
    bool on = true;
    for (int s = 0; s < 3; ++s) on = on && std::abs(m.x0[3 * m.face_nodes[3 * f + s] + 2] - z) <= tol;
    if (on) out.push_back(f);
  }
  return out;
}

}  // namespace jetgroove::fdem::testing
