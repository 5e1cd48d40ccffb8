// Helpers shared by the fdem tests: a structured (Kuhn) tet mesh of a box, and small builders.
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include <cstdlib>

#include "fdem/mesh.hpp"
#include "fdem/settings.hpp"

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

// Homogeneous Macro granite block (PHYSICS.md 4) under the benchmark confinement (PHYSICS.md 5)
// with the jet on: 6 mm cube, fracturable refined zone 3.2 mm wide and 1.6 mm deep. h_fine
// [m] is read from the environment variable `h_env` when set (refinement studies), one thread
// (results do not depend on it, and a shared 2-core machine makes OpenMP barriers expensive).
inline FdemSettings macro_jet_block(const char* h_env, double end_time) {
  FdemSettings s;
  s.mesh.source = MeshSource::Box;
  s.mesh.box.domain = {{-3e-3, -3e-3, -3e-3}, {3e-3, 3e-3, 0}};
  s.mesh.box.refined = {{-1.6e-3, -1.6e-3, -1.6e-3}, {1.6e-3, 1.6e-3, 0}};
  const char* h = std::getenv(h_env);
  s.mesh.box.h_fine = h ? std::atof(h) : 0.3e-3;
  s.mesh.box.h_coarse = 1.0e-3;
  s.mesh.box.transition = 1e-3;
  s.mesh.has_fracturable_box = true;
  s.mesh.fracturable = s.mesh.box.refined;
  s.material = {2630.0, 67.3e9, 0.27, 0.1};
  s.joints = {8.9e6, 22.9e6, 1.08, 0.1, 1.0, 10.0, 10.0};
  s.end_time = end_time;
  s.solver.audit_interval = 100;
  s.solver.audit_tolerance = 0.5;  // measured and asserted by the tests instead of stopping
  s.solver.parallel_min = 1 << 28;
  s.equilibrium = {true, 0.0, 1e-6, 1e-4, 0.0};
  s.loads.has_confinement = true;
  s.loads.confinement = {20e6, 20e6, 20e6};
  s.loads.gravity = {0, 0, -9.81};
  s.loads.constraints = {{"zmin", "xyz"}};
  s.loads.jet = true;
  return s;
}

// Solver settings of the small crater/contact tests: an audit every 10 steps, no thermo log.
inline SolverSettings quiet_solver() {
  SolverSettings ss;
  ss.audit_interval = 10;
  ss.thermo_interval = 1e9;
  return ss;
}

}  // namespace jetgroove::fdem::testing
