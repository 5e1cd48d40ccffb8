// Helpers shared by the fdem tests: a structured (Kuhn) tet mesh of a box, and small builders
// (the benchmark-like jet block, a quiet solver, a cracking bar).
#pragma once
#include <array>
#include <cmath>
#include <vector>

#include <cstdlib>
#include <string>

#include "common/config.hpp"

#include "fdem/loads.hpp"
#include "fdem/mesh.hpp"
#include "fdem/model.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/settings.hpp"
#include "fdem/tet_kernel.hpp"
#include "fdem/topology.hpp"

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

// Jointed bar (12 x 2 x 2 cells, 0.12 x 0.02 x 0.02 m, E 50 GPa, weak joints T 2 MPa) fixed
// at x = 0 and pulled at x = L by a suction ramped past the tensile strength and back, viscous
// damping 0.05: joints soften and break (the joint screen and sweep tests).
inline Model cracking_bar() {
  constexpr double kE = 50e9, kRho = 2500.0;
  TetMesh mesh = structured_box(12, 2, 2, 0.12, 0.02, 0.02);
  Model m;
  m.topo = build_topology(mesh, std::vector<uint8_t>(mesh.tet_count(), 0));
  m.laws = {make_tet_law(kRho, kE, 0.0)};
  m.joint_props = {{2e6, 4e6, 0.6, 20.0, 60.0, 10.0 * kE, 10.0 * kE}};
  m.damping_ratio = {0.05};
  finish_model(m);
  for (int32_t n : nodes_of_faces(m.topo, faces_on_plane(m.topo, 0, 0.0, 1e-9))) m.fixed[n] = kFixAll;
  PressureLoad l;
  l.name = "end";
  l.faces = faces_on_plane(m.topo, 0, 0.12, 1e-9);
  l.pressure = -3e6;
  l.scale = TimeFunction{{0, 2e-4, 4e-4}, {0, 1, 0}};
  m.loads.push_back(std::move(l));
  m.loads.back().prepare();
  return m;
}

// A small valid `fdem:` block (a 4 mm box at h 1 mm, Macro granite and joints: lines 1-4 of
// case.yaml) followed by `tail`, its own lines from line 5 on (time, loads, ...), parsed.
inline FdemSettings parse_small_block(const std::string& tail) {
  const std::string text = std::string(R"(fdem:
  mesh: {source: box, domain: [-2e-3, -2e-3, -2e-3, 2e-3, 2e-3, 0], h_coarse: 1 mm}
  material: {density: 2630, youngs_modulus: 67.3 GPa, poisson_ratio: 0.27}
  joints: {tensile_strength: 8.9 MPa, cohesion: 22.9 MPa, tan_phi: 1.08, g_ic: 0.1, g_iic: 1}
)") + tail;
  const common::KeySpec root = common::KeySpec::map("case", "test case", {fdem_schema()});
  return parse_fdem_settings(common::Config::parse(text, "case.yaml", root).root().map("fdem"));
}

}  // namespace jetgroove::fdem::testing
