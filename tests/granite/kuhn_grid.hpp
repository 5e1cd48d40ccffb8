// Test helper: a hand-built conforming tet mesh (nx x ny x nz unit cubes of size h, each split
// into 6 Kuhn tets around its main diagonal) with tet centroids and joint -> tet pairs from
// shared faces, independent of the fdem mesh code.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <vector>

namespace jetgroove::fdem::test {

struct KuhnGrid {
  std::vector<double> centroid;     // [3T] [m]
  std::vector<int32_t> joint_tets;  // [2J]
  int32_t tets() const { return static_cast<int32_t>(centroid.size() / 3); }
};

inline KuhnGrid kuhn_grid(int nx, int ny, int nz, double h) {
  auto node = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  // The 6 tets of a cube: paths 0 -> 7 through the cube's corners along +x, +y, +z in each order.
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  KuhnGrid g;
  std::map<std::array<int, 3>, int32_t> face_owner;
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perms) {
          int c[3] = {i, j, k};
          std::array<int, 4> v;
          v[0] = node(c[0], c[1], c[2]);
          double cen[3] = {c[0] * h, c[1] * h, c[2] * h};
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            v[s + 1] = node(c[0], c[1], c[2]);
            for (int a = 0; a < 3; ++a) cen[a] += c[a] * h;
          }
          const int32_t t = g.tets();
          for (int a = 0; a < 3; ++a) g.centroid.push_back(cen[a] / 4.0);
          for (int f = 0; f < 4; ++f) {
            std::array<int, 3> key;
            for (int m = 0, n = 0; m < 4; ++m)
              if (m != f) key[n++] = v[m];
            std::sort(key.begin(), key.end());
            auto [it, fresh] = face_owner.emplace(key, t);
            if (!fresh) {
              g.joint_tets.push_back(it->second);
              g.joint_tets.push_back(t);
            }
          }
        }
  return g;
}

}  // namespace jetgroove::fdem::test
