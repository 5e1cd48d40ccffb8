// Helpers shared by the fdem tests: a structured (Kuhn) tet mesh of a box, and small builders.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include "fdem/mesh.hpp"

namespace jetgroove::fdem::testing {

// Box [0,lx]x[0,ly]x[0,lz] split into nx*ny*nz cubes of 6 tets each (Kuhn split along the
// main diagonal, conforming across cubes), positive orientation.
inline TetMesh structured_box(int nx, int ny, int nz, double lx, double ly, double lz) {
  TetMesh m;
  auto id = [&](int i, int j, int k) { return (k * (ny + 1) + j) * (nx + 1) + i; };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) {
        m.x.push_back(lx * i / nx);
        m.x.push_back(ly * j / ny);
        m.x.push_back(lz * k / nz);
      }
  const int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i)
        for (const auto& p : perms) {
          int c[3] = {0, 0, 0};
          int32_t n[4];
          n[0] = id(i, j, k);
          for (int s = 0; s < 3; ++s) {
            c[p[s]] = 1;
            n[s + 1] = id(i + c[0], j + c[1], k + c[2]);
          }
          const double q = tet_quality(&m.x[3 * n[0]], &m.x[3 * n[1]], &m.x[3 * n[2]], &m.x[3 * n[3]]);
          if (q < 0) std::swap(n[2], n[3]);
          m.tets.insert(m.tets.end(), n, n + 4);
          m.tet_tag.push_back(0);
        }
  return m;
}

}  // namespace jetgroove::fdem::testing
