// The fracture-to-crater chain in the solver (issue 6): water pressure on the evolving wetted
// surface (closed cavity, disconnected and connected cracks), removal of a pre-cut cube by each
// policy with crater metrics equal to its geometry, removed energy in the audit, and bitwise
// identical results for 1 and 2 threads. Small structured blocks, so each test runs in < 1 s.
#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>

#include "fdem/crater.hpp"
#include "fdem/node_kernel.hpp"
#include "fdem/simulation.hpp"
#include "fdem_test_util.hpp"

namespace jetgroove::fdem {
namespace {

constexpr double kH = 1e-3;     // cell size [m]
constexpr double kRho = 2630;   // [kg/m3]
constexpr double kPb = 20e6;    // [Pa]

// n^3 cells of size kH, fully jointed granite-like rock with joints too strong to break
// here (1 GPa tension), so only the pre-cut cracks open and the geometry stays exact; base
// fixed; "water" on zmax (or on every boundary face) with the given field (empty: uniform kPb).
Model block(int n, bool water_everywhere, const PressureField& field = {}, double cell = kH) {
  TetMesh mesh = testing::structured_box(n, n, n, n * cell, n * cell, n * cell);
  Model m;
  m.topo = build_topology(mesh, {});
  m.laws = {make_tet_law(kRho, 67.3e9, 0.27)};
  m.damping_ratio = {0.0};
  m.joint_props = {{1e9, 3e9, 1.08, 100.0, 1000.0, 673e9, 673e9}};
  PressureLoad w;
  w.name = "water";
  w.pressure = kPb;
  w.field = field;
  if (water_everywhere)
    for (int32_t f = 0; f < m.topo.face_count(); ++f) w.faces.push_back(f);
  else
    w.faces = faces_on_plane(m.topo, 2, n * cell, 1e-12);
  m.loads.push_back(w);
  finish_model(m);
  if (!water_everywhere)
    for (int32_t i : nodes_of_faces(m.topo, faces_on_plane(m.topo, 2, 0.0, 1e-12))) m.fixed[i] = kFixAll;
  return m;
}

void tet_centroid(const Topology& t, int32_t tet, double c[3]) {
  for (int k = 0; k < 3; ++k) c[k] = 0.0;
  for (int a = 0; a < 4; ++a)
    for (int k = 0; k < 3; ++k) c[k] += 0.25 * t.x0[3 * t.tet_nodes[4 * tet + a] + k];
}

bool in_cell(const Topology& t, int32_t tet, int i, int j, int k) {
  double c[3];
  tet_centroid(t, tet, c);
  return std::floor(c[0] / kH) == i && std::floor(c[1] / kH) == j && std::floor(c[2] / kH) == k;
}

// Joints whose face lies in the plane x[axis] = value with its centroid inside (lo, hi) on the
// two other axes (in cell units).
std::vector<int32_t> joints_on_plane(const Topology& t, int axis, double value, double lo[2], double hi[2]) {
  std::vector<int32_t> out;
  for (int32_t j = 0; j < t.joint_count(); ++j) {
    double c[3] = {0, 0, 0};
    bool on = true;
    for (int a = 0; a < 3; ++a) {
      const double* p = &t.x0[3 * t.joint_nodes[6 * j + a]];
      on = on && std::abs(p[axis] - value) < 1e-12;
      for (int k = 0; k < 3; ++k) c[k] += p[k] / 3.0;
    }
    const int u = (axis + 1) % 3, v = (axis + 2) % 3;
    if (on && c[u] > lo[0] && c[u] < hi[0] && c[v] > lo[1] && c[v] < hi[1]) out.push_back(j);
  }
  return out;
}

// Joints with exactly one tet in cell (i, j, k): cutting them frees the cell's 6 tets.
std::vector<int32_t> cell_boundary_joints(const Topology& t, int i, int j, int k) {
  std::vector<int32_t> out;
  for (int32_t jt = 0; jt < t.joint_count(); ++jt)
    if (in_cell(t, t.joint_tets[2 * jt], i, j, k) != in_cell(t, t.joint_tets[2 * jt + 1], i, j, k))
      out.push_back(jt);
  return out;
}

double slot_norm(const Crater& c, int32_t face) {
  double s = 0.0;
  for (int q = 0; q < 9; ++q) s += c.slots()[9 * face + q] * c.slots()[9 * face + q];
  return std::sqrt(s);
}

FractureSettings settings(RemovalPolicy p, int interval = 10) {
  FractureSettings fs;
  fs.removal.policy = p;
  fs.removal_interval = interval;
  return fs;
}

SolverSettings solver() { return testing::quiet_solver(); }

TEST(CraterPressure, ClosedFullyWettedCavityHasNoNetForce) {
  // Every face of every tet wetted (all joints cut, water on the whole outer surface): each
  // tet is a closed, fully wetted surface under uniform p, so its net pressure force vanishes
  // to round-off; 1e-9 p A is the bound (round-off here is ~1e-16 p A).
  Model m = block(2, true);
  Simulation sim(std::move(m), solver());
  std::vector<int32_t> all(sim.model().topo.joint_count());
  for (size_t j = 0; j < all.size(); ++j) all[j] = static_cast<int32_t>(j);
  sim.precut_joints(all);
  // Nothing is attached to a fixed body here, so every tet is a detached fragment: the free
  // policy with a far limit keeps them all.
  FractureSettings fs = settings(RemovalPolicy::Free, 5);
  fs.removal.max_displacement = 1.0;
  for (int k = 0; k < 3; ++k) {
    fs.removal.region_min[k] = -1.0;
    fs.removal.region_max[k] = 1.0;
  }
  sim.enable_fracture(fs, CraterSettings{}, "water");
  sim.run(20 * sim.dt());  // deforms the mesh a little under the pressure
  const Crater& c = *sim.crater();
  const SurfaceFaces& f = c.wetted().faces();
  ASSERT_EQ(static_cast<int32_t>(c.active_faces().size()), f.count());
  const int32_t nt = sim.model().topo.tet_count();
  std::vector<double> net(3 * nt, 0.0), area(nt, 0.0);
  for (int32_t face = 0; face < f.count(); ++face) {
    const int32_t t = f.tet[face];
    const double* a = &sim.x()[3 * f.nodes[3 * face]];
    const double* b = &sim.x()[3 * f.nodes[3 * face + 1]];
    const double* d = &sim.x()[3 * f.nodes[3 * face + 2]];
    const double e1[3] = {b[0] - a[0], b[1] - a[1], b[2] - a[2]}, e2[3] = {d[0] - a[0], d[1] - a[1], d[2] - a[2]};
    const double cr[3] = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
    area[t] += 0.5 * std::sqrt(cr[0] * cr[0] + cr[1] * cr[1] + cr[2] * cr[2]);
    for (int q = 0; q < 3; ++q)
      for (int k = 0; k < 3; ++k) net[3 * t + k] += c.slots()[9 * face + 3 * q + k];
  }
  double total[3] = {0, 0, 0}, worst = 0.0, area_sum = 0.0;
  for (int32_t t = 0; t < nt; ++t) {
    area_sum += area[t];
    for (int k = 0; k < 3; ++k) total[k] += net[3 * t + k];
    worst = std::max(worst, std::hypot(net[3 * t], net[3 * t + 1], net[3 * t + 2]) / (kPb * area[t]));
  }
  std::printf("closed cavity: worst per-tet |net| / (p A) %.3e, whole block %.3e\n", worst,
              std::hypot(total[0], total[1], total[2]) / (kPb * area_sum));
  EXPECT_LT(worst, 1e-9);
  EXPECT_LT(std::hypot(total[0], total[1], total[2]) / (kPb * area_sum), 1e-9);
  // And the pressure is really there: a face carries p times its area.
  EXPECT_GT(slot_norm(c, 0), 0.1 * kPb * kH * kH / 2 / std::sqrt(3.0));
}

TEST(CraterPressure, DisconnectedCrackStaysDryAndAConnectedOneIsWettedInOneUpdate) {
  Model m = block(4, false);
  Simulation sim(std::move(m), solver());
  const Topology& t = sim.model().topo;
  double lo[2] = {kH * 1.01, kH * 1.01}, hi[2] = {3 * kH * 0.99, 3 * kH * 0.99};
  const std::vector<int32_t> buried = joints_on_plane(t, 2, 2 * kH, lo, hi);  // z = 2h
  double lo_v[2] = {kH * 1.01, 2 * kH}, hi_v[2] = {3 * kH * 0.99, 4 * kH};  // (y, z) on x = 2h
  const std::vector<int32_t> vertical = joints_on_plane(t, 0, 2 * kH, lo_v, hi_v);
  ASSERT_EQ(buried.size(), 8u);   // 4 cells x 2 triangles
  ASSERT_EQ(vertical.size(), 8u);
  const int interval = 10;
  sim.enable_fracture(settings(RemovalPolicy::Exposed, interval), CraterSettings{}, "water");
  const size_t top = sim.crater()->active_faces().size();
  sim.precut_joints(buried);
  for (int s = 0; s < interval + 1; ++s) sim.step();  // one refresh, then a pressure evaluation
  const Crater& c = *sim.crater();
  auto wet = [&](const std::vector<int32_t>& js) {
    int n = 0;
    for (int32_t j : js)
      for (int s = 0; s < 2; ++s) n += c.wetted().wetted()[c.wetted().faces().joint_face(j, s)];
    return n;
  };
  auto loaded = [&](const std::vector<int32_t>& js) {
    double s = 0.0;
    for (int32_t j : js)
      for (int k = 0; k < 2; ++k) s += slot_norm(c, c.wetted().faces().joint_face(j, k));
    return s;
  };
  EXPECT_EQ(c.broken_joints(), 8);
  EXPECT_EQ(wet(buried), 0);
  EXPECT_EQ(loaded(buried), 0.0);  // exactly: its slots are never written
  EXPECT_EQ(c.active_faces().size(), top);
  sim.precut_joints(vertical);
  for (int s = 0; s < interval; ++s) sim.step();  // exactly one more refresh (+1 evaluation)
  EXPECT_EQ(c.broken_joints(), 16);
  EXPECT_EQ(wet(vertical), 16);
  EXPECT_EQ(wet(buried), 16);  // reached through the vertical crack in the same update
  EXPECT_EQ(c.active_faces().size(), top + 32);
  for (int32_t j : buried)
    for (int k = 0; k < 2; ++k)
      EXPECT_GT(slot_norm(c, c.wetted().faces().joint_face(j, k)), 0.0);
}

// fracture.crack_pressure_factor k: a wetted crack face carries Pb + k (p - Pb), the top the
// full p. The crack is dry until the refresh that wets it, so both runs are bitwise equal up to
// the first evaluation after it: there the crack slots scale by exactly (Pb + k dp)/(Pb + dp)
// (the face forces are linear in the pressure; tolerance: rounding of that ratio, 1e-12).
TEST(CraterPressure, CrackFacesCarryTheFactorOfTheJetIncrement) {
  constexpr double kDp = 100e6;
  const PressureField jet = [](const double*, std::size_t n, double, double* out) {
    std::fill_n(out, n, kPb + kDp);
  };
  const int interval = 10;
  auto run = [&](double k, std::vector<double>& crack, std::vector<double>& top) {
    Simulation sim(block(4, false, jet), solver());
    double lo_v[2] = {kH * 1.01, 2 * kH}, hi_v[2] = {3 * kH * 0.99, 4 * kH};  // (y, z) on x = 2h
    const std::vector<int32_t> vertical = joints_on_plane(sim.model().topo, 0, 2 * kH, lo_v, hi_v);
    FractureSettings fs = settings(RemovalPolicy::Exposed, interval);
    fs.crack_pressure_factor = k;
    fs.still_pressure = kPb;
    sim.enable_fracture(fs, CraterSettings{}, "water");
    const Crater& c = *sim.crater();
    for (int32_t f : c.active_faces()) top.push_back(slot_norm(c, f));
    sim.precut_joints(vertical);
    for (int s = 0; s < interval + 1; ++s) sim.step();
    for (int32_t j : vertical)
      for (int s = 0; s < 2; ++s) crack.push_back(slot_norm(c, c.wetted().faces().joint_face(j, s)));
  };
  std::vector<double> crack1, top1, crack_k, top_k;
  run(1.0, crack1, top1);
  run(0.25, crack_k, top_k);
  ASSERT_EQ(crack1.size(), 16u);
  EXPECT_EQ(top1, top_k);
  const double ratio = (kPb + 0.25 * kDp) / (kPb + kDp);
  for (size_t i = 0; i < crack1.size(); ++i) {
    ASSERT_GT(crack1[i], 0.0);
    EXPECT_NEAR(crack_k[i] / crack1[i], ratio, 1e-12) << i;
  }
}

// fracture.fill_aperture w: a crack the water reaches fills at the Poiseuille rate w^2 dp /
// (12 mu L^2) (L the joint's tet size) and is wetted when full; the cracks behind it start
// then. A vertical crack two cells deep from the top under Pb + 100 MPa: a joint k hops from
// the wetted top (k - 1 crack triangles between, across shared edges) is wetted k filling
// times tau after the precut. w = 10 um dominates the crack's own opening (~1 um here), so
// tau is the same for every joint. Tolerance: the break is seen, and the water arrives, at the
// first refresh (within `interval` steps of the precut), and the filling advances at the
// refreshes, so each hop can end up to one interval late: k tau - interval <= step <= k tau +
// (k + 1) interval (the lower bound allows an advance crediting the interval before arrival).
constexpr double kFillDp = 100e6, kFillW = 1e-5, kFillMu = 1e-3;  // [Pa], [m], [Pa s]
constexpr int kFillInterval = 10;

// The filling test block: 4 x 4 x 4 mm in n^3 cells under Pb + kFillDp with crack filling on at
// w0 and viscosity mu (fill_length `distance`, fill_width `fixed` if asked), refreshed every
// `interval` steps; crack: the vertical crack 2 mm deep and 2 mm wide from the top on x = 2 mm
// (8 joints at n = 4), precut if asked.
struct FillBlock {
  bool precut = false, by_distance = false, width_fixed = false;
  int n = 4, interval = kFillInterval;
  double w0 = kFillW, mu = kFillMu;  // [m], [Pa s]
};

std::unique_ptr<Simulation> filling_block(std::vector<int32_t>& crack, const FillBlock& b = {}) {
  const PressureField jet = [](const double*, std::size_t n, double, double* out) {
    std::fill_n(out, n, kPb + kFillDp);
  };
  auto sim = std::make_unique<Simulation>(block(b.n, false, jet, 4 * kH / b.n), solver());
  double lo[2] = {kH * 1.01, 2 * kH}, hi[2] = {3 * kH * 0.99, 4 * kH};  // (y, z) on x = 2 mm
  crack = joints_on_plane(sim->model().topo, 0, 2 * kH, lo, hi);
  FractureSettings fs = settings(RemovalPolicy::Exposed, b.interval);
  fs.still_pressure = kPb;
  fs.fill_aperture = b.w0;
  fs.fill_viscosity = b.mu;
  fs.fill_by_distance = b.by_distance;
  fs.fill_width_fixed = b.width_fixed;
  sim->enable_fracture(fs, CraterSettings{}, "water");
  if (b.precut) sim->precut_joints(crack);
  return sim;
}

TEST(CraterFilling, ReachedCrackIsWettedAfterThePoiseuilleFillingTimePerHop) {
  const int interval = kFillInterval;
  std::vector<int32_t> crack;
  const std::unique_ptr<Simulation> owner = filling_block(crack);
  Simulation& sim = *owner;
  ASSERT_EQ(crack.size(), 8u);
  const Crater& c = *sim.crater();
  const SurfaceFaces& sf = c.wetted().faces();
  // Hops from the wetted top across shared edges, through the crack's faces only.
  std::vector<int> hop(sf.count(), -1);
  std::vector<int32_t> frontier = c.active_faces();
  for (int32_t f : frontier) hop[f] = 0;
  std::vector<uint8_t> in_crack(sim.model().topo.joint_count(), 0);
  for (int32_t j : crack) in_crack[j] = 1;
  for (int k = 1; !frontier.empty(); ++k) {
    std::vector<int32_t> next;
    for (int32_t f : frontier)
      for (int32_t q = sf.adj_off[f]; q < sf.adj_off[f + 1]; ++q) {
        const int32_t g = sf.adj[q];
        if (hop[g] >= 0 || sf.joint[g] < 0 || !in_crack[sf.joint[g]]) continue;
        for (int side = 0; side < 2; ++side) {  // both faces of the joint fill together
          const int32_t h = sf.joint_face(sf.joint[g], side);
          if (hop[h] < 0) {
            hop[h] = k;
            next.push_back(h);
          }
        }
      }
    frontier = next;
  }
  sim.precut_joints(crack);
  const double L = sim.model().joint_h[crack[0]];
  for (int32_t j : crack) ASSERT_DOUBLE_EQ(sim.model().joint_h[j], L);
  const double steps = 12.0 * kFillMu * L * L / (kFillW * kFillW * kFillDp) / sim.dt();  // tau [steps]
  ASSERT_GT(steps, 10.0 * interval);  // resolved by the refreshes
  std::vector<int> wet_step(crack.size(), -1);
  int max_hop = 0;
  for (int32_t j : crack) max_hop = std::max(max_hop, hop[sf.joint_face(j, 0)]);
  ASSERT_GE(max_hop, 3);  // a chain, not one row
  for (int s = 1; s <= static_cast<int>((max_hop + 1) * steps); ++s) {
    sim.step();
    for (size_t i = 0; i < crack.size(); ++i)
      if (wet_step[i] < 0 && c.wetted().wetted()[sf.joint_face(crack[i], 0)] &&
          c.wetted().wetted()[sf.joint_face(crack[i], 1)])
        wet_step[i] = s;
  }
  for (size_t i = 0; i < crack.size(); ++i) {
    const int k = hop[sf.joint_face(crack[i], 0)];
    ASSERT_GT(k, 0) << "joint " << crack[i] << " not reachable from the top";
    EXPECT_GE(wet_step[i], k * steps - interval) << "joint " << crack[i] << ", hop " << k;
    EXPECT_LE(wet_step[i], k * steps + (k + 1) * interval) << "joint " << crack[i] << ", hop " << k;
  }
}

// Steps the run until every joint of `crack` has both faces wetted (at most max_steps);
// returns the step at which each was (-1: not by then).
std::vector<int> crack_wet_steps(Simulation& sim, const std::vector<int32_t>& crack, int max_steps) {
  const Crater& c = *sim.crater();
  const SurfaceFaces& sf = c.wetted().faces();
  std::vector<int> wet_step(crack.size(), -1);
  size_t left = crack.size();
  for (int s = 1; s <= max_steps && left > 0; ++s) {
    sim.step();
    for (size_t i = 0; i < crack.size(); ++i)
      if (wet_step[i] < 0 && c.wetted().wetted()[sf.joint_face(crack[i], 0)] &&
          c.wetted().wetted()[sf.joint_face(crack[i], 1)]) {
        wet_step[i] = s;
        --left;
      }
  }
  return wet_step;
}

// For fill_length `distance`: per crack joint the largest squared distance of its vertices
// from the nearest top face centroid [m^2] into dmax2; returns e^2 [m^2], the largest excess of
// a crack vertex's squared distance over its squared depth below the top (the centroids'
// lateral offset: d^2 = depth^2 + offset^2).
double front_geometry(const Simulation& sim, const std::vector<int32_t>& crack, std::vector<double>& dmax2) {
  const Topology& t = sim.model().topo;
  const SurfaceFaces& sf = sim.crater()->wetted().faces();
  const double z_top = 4 * kH;
  std::vector<double> q;  // top face centroids [3 per face]
  for (int32_t f : sim.crater()->active_faces())
    for (int k = 0; k < 3; ++k)
      q.push_back((t.x0[3 * sf.nodes[3 * f] + k] + t.x0[3 * sf.nodes[3 * f + 1] + k] + t.x0[3 * sf.nodes[3 * f + 2] + k]) / 3.0);
  dmax2.assign(crack.size(), 0.0);
  double e2 = 0.0;
  for (size_t i = 0; i < crack.size(); ++i)
    for (int v = 0; v < 3; ++v) {
      const double* p = &t.x0[3 * t.joint_nodes[6 * crack[i] + v]];
      double d2 = 1e300;
      for (size_t f = 0; f < q.size(); f += 3)
        d2 = std::min(d2, (p[0] - q[f]) * (p[0] - q[f]) + (p[1] - q[f + 1]) * (p[1] - q[f + 1]) +
                              (p[2] - q[f + 2]) * (p[2] - q[f + 2]));
      dmax2[i] = std::max(dmax2[i], d2);
      e2 = std::max(e2, d2 - (z_top - p[2]) * (z_top - p[2]));
    }
  return e2;
}

constexpr double kFrontTime = 6.0 * kFillMu / (kFillW * kFillW * kFillDp);  // 6 mu / (w^2 dp) [s/m^2]

// fracture.fill_length `distance`: the water fills a reached crack joint as a Poiseuille front
// fed from the crater faces would (at distance x it moves at w^2 dp / (12 mu x)), from where it
// enters the joint to the joint's farthest vertex, so a joint is wetted when the continuum front
// reaches its farthest vertex: at 6 mu d_max^2 / (w^2 dp), d_max that vertex's distance from the
// nearest top face centroid. Bounds: distances are to centroids, not to the top plane, so the
// front starts at the top vertices' offset (at most e, front_geometry), and the wetting is seen
// at the refreshes (one interval per joint of the chain, at most 8, late; the first credited one
// interval early): 6 mu (d_max^2 - e^2) / (w^2 dp) - interval <= t <= 6 mu (d_max^2 + e^2) /
// (w^2 dp) + 9 intervals.
TEST(CraterFilling, DistanceFillingWetsEachJointWhenThePoiseuilleFrontPassesIt) {
  std::vector<int32_t> crack;
  const std::unique_ptr<Simulation> sim = filling_block(crack, {.by_distance = true});
  ASSERT_EQ(crack.size(), 8u);
  std::vector<double> dmax2;
  const double e2 = front_geometry(*sim, crack, dmax2), slack = kFillInterval * sim->dt();
  sim->precut_joints(crack);
  const double last = kFrontTime * (*std::max_element(dmax2.begin(), dmax2.end()) + e2) + 9 * slack;
  const std::vector<int> wet_step = crack_wet_steps(*sim, crack, static_cast<int>(last / sim->dt()) + 1);
  for (size_t i = 0; i < crack.size(); ++i) {
    EXPECT_GE(wet_step[i] * sim->dt(), kFrontTime * (dmax2[i] - e2) - slack) << "joint " << crack[i];
    EXPECT_LE(wet_step[i] * sim->dt(), kFrontTime * (dmax2[i] + e2) + 9 * slack) << "joint " << crack[i];
  }
}

// The point of fill_length `distance`: the same vertical crack, 2 mm deep (X) from the top, at
// n = 4 and 8 cells across the block, refreshed every step. Continuum: a Poiseuille front fed at
// the top reaches depth X after 6 mu X^2 / (w^2 dp); the last joint is wetted within 6 mu e^2 /
// (w^2 dp) of it (the centroid offset, front_geometry: 5.6 % at n = 4, 1.4 % at n = 8) plus one
// step per joint of its chain (the crack has 8 / 32 joints). The hop rule fills hop by hop in
// 12 mu L^2 / (w^2 dp): at half the element size twice the hops, each a quarter as long, so in
// about half the time.
TEST(CraterFilling, DistanceFillingWetsACrackInThePoiseuilleTimeOfItsDepthAtAnyElementSize) {
  const double continuum = kFrontTime * 4e-6;  // X = 2 mm
  double last[2][2];                           // [mode hop, distance][n 4, 8] wetting time of the whole crack [s]
  for (int mode = 0; mode < 2; ++mode)
    for (int r = 0; r < 2; ++r) {
      std::vector<int32_t> crack;
      const std::unique_ptr<Simulation> sim =
          filling_block(crack, {.precut = true, .by_distance = mode == 1, .n = 4 << r, .interval = 1});
      std::vector<double> dmax2;
      const double e2 = front_geometry(*sim, crack, dmax2);
      const std::vector<int> wet = crack_wet_steps(*sim, crack, 200000);
      ASSERT_EQ(std::count(wet.begin(), wet.end(), -1), 0);
      last[mode][r] = *std::max_element(wet.begin(), wet.end()) * sim->dt();
      if (mode == 0) continue;
      EXPECT_GE(last[1][r], continuum - kFrontTime * e2 - sim->dt()) << "n = " << (4 << r);
      EXPECT_LE(last[1][r], continuum + kFrontTime * e2 + static_cast<double>(crack.size()) * sim->dt()) << "n = " << (4 << r);
    }
  std::printf("crack of 2 mm wetted at n 4 / 8: hop %.4e / %.4e s, distance %.4e / %.4e s, 6 mu X^2 / (w^2 dp) %.4e s\n",
              last[0][0], last[0][1], last[1][0], last[1][1], continuum);
  EXPECT_LT(last[0][1] / last[0][0], 0.6);  // the hop rule's time falls with the element size
}

// fracture.fill_width: with `opening` a crack whose opening exceeds w0 fills at its opening's
// rate, with `fixed` at w0's whatever the opening. w0 0.2 um under the crack's opening here
// (0.5-1.2 um as the block rings; measured below: it must exceed w0): the first joints (next
// to the top) are wetted after 12 mu L^2 / (w0^2 dp) with `fixed` (within the refresh grid, as
// in the hop test), in under half of it with `opening`. mu 1e-6 Pa s keeps the run to ~700
// steps (the times scale with mu; the openings do not depend on it).
TEST(CraterFilling, FixedWidthFillsAtTheClosedCrackApertureWhateverTheOpening) {
  constexpr double w0 = 0.2e-6, mu = 1e-6;
  double first[2] = {0.0, 0.0}, opening = 0.0, tau = 0.0, dt = 0.0;  // [s], [m], [s], [s]
  for (int fixed = 1; fixed >= 0; --fixed) {
    std::vector<int32_t> crack;  // precut: open from the start
    const std::unique_ptr<Simulation> sim =
        filling_block(crack, {.precut = true, .width_fixed = fixed == 1, .w0 = w0, .mu = mu});
    const double L = sim->model().joint_h[crack[0]];
    tau = 12.0 * mu * L * L / (w0 * w0 * kFillDp);
    dt = sim->dt();
    const Crater& c = *sim->crater();
    const SurfaceFaces& sf = c.wetted().faces();
    int s = 0;
    for (bool wet = false; !wet && s < static_cast<int>(tau / dt) + 2 * kFillInterval;) {
      sim->step();
      ++s;
      for (int32_t j : crack) wet = wet || c.wetted().wetted()[sf.joint_face(j, 0)];
    }
    first[fixed] = s * dt;
    if (fixed == 0)
      for (int32_t j : crack)
        opening = std::max(opening, joint_aperture(&sim->model().topo.joint_nodes[6 * j], sim->x().data()));
  }
  std::printf("first joint wetted: fixed %.4e s (12 mu L^2 / (w0^2 dp) %.4e s), opening %.4e s; largest opening %.3e m\n",
              first[1], tau, first[0], opening);
  EXPECT_GT(opening, w0);
  EXPECT_GE(first[1], tau - kFillInterval * dt);
  EXPECT_LE(first[1], tau + 2 * kFillInterval * dt);
  EXPECT_LT(first[0], 0.5 * tau);
}

// A run saved while cracks are filling (about half way) and resumed ends bitwise where the
// uninterrupted run does: the filled fractions, the wetted state and the time to the next
// filling are in the checkpoint (for fill_length `distance` the distances are recomputed from
// them).
class CraterFillingResume : public ::testing::TestWithParam<bool> {};

TEST_P(CraterFillingResume, CheckpointResumeIsBitwiseIdentical) {
  std::vector<int32_t> crack;
  const bool by_distance = GetParam();
  const std::unique_ptr<Simulation> full = filling_block(crack, {.precut = true, .by_distance = by_distance}),
                                    first = filling_block(crack, {.precut = true, .by_distance = by_distance}),
                                    resumed = filling_block(crack, {.by_distance = by_distance});
  for (int i = 0; i < 1200; ++i) full->step();
  for (int i = 0; i < (by_distance ? 200 : 405); ++i) first->step();  // mid-filling (~350 / ~1100 steps in all)
  ASSERT_FALSE(first->crater()->wetted().filling().empty());
  // One file per parameter and process: ctest runs the two parameters at the same time.
  const std::string file = (std::filesystem::temp_directory_path() /
                            ("jetgroove_crater_filling_ckpt_" + std::string(by_distance ? "distance_" : "hop_") +
                             std::to_string(getpid()) + ".h5")).string();
  {
    H5::H5File f(file, H5F_ACC_TRUNC);
    H5::Group g = f.createGroup("simulation");
    first->save_state(g);
  }
  {
    H5::H5File f(file, H5F_ACC_RDONLY);
    resumed->load_state(f.openGroup("simulation"));
  }
  std::filesystem::remove(file);
  // The time to the next filling, read by the fast forward and the early stop between refreshes
  // (a resumed run once saw none until its first refresh and jumped to end_time).
  ASSERT_TRUE(std::isfinite(first->crater()->next_wetting_at()));
  EXPECT_EQ(resumed->crater()->next_wetting_at(), first->crater()->next_wetting_at());
  while (resumed->step_count() < full->step_count()) resumed->step();
  EXPECT_TRUE(full->crater()->wetted().filling().empty());  // every hop done
  EXPECT_EQ(resumed->crater()->wetted().wetted(), full->crater()->wetted().wetted());
  EXPECT_EQ(std::memcmp(resumed->x().data(), full->x().data(), 8 * full->x().size()), 0);
  EXPECT_EQ(std::memcmp(resumed->v().data(), full->v().data(), 8 * full->v().size()), 0);
}

INSTANTIATE_TEST_SUITE_P(FillLength, CraterFillingResume, ::testing::Values(false, true),
                         [](const ::testing::TestParamInfo<bool>& p) { return p.param ? "Distance" : "Hop"; });

struct RemovalRun {
  CraterRecord record;
  double removed_energy = 0.0, max_relative = 0.0;
  std::vector<double> x;
};

// A cube cell pre-cut from the block under a jet-like field (Pb + 100 MPa Gaussian around the
// top cell (1, 1)), run for 5 refreshes with the given policy.
RemovalRun run_cut_cube(RemovalPolicy p, int cell_k, int32_t parallel_min = 4096) {
  const PressureField jet = [](const double* xyz, std::size_t n, double, double* out) {
    for (std::size_t i = 0; i < n; ++i) {
      const double dx = xyz[3 * i] - 1.5 * kH, dy = xyz[3 * i + 1] - 1.5 * kH;
      out[i] = kPb + 100e6 * std::exp(-(dx * dx + dy * dy) / (4 * kH * kH));
    }
  };
  Model m = block(4, false, jet);
  SolverSettings ss = solver();
  ss.parallel_min = parallel_min;
  Simulation sim(std::move(m), ss);
  sim.precut_joints(cell_boundary_joints(sim.model().topo, 1, 1, cell_k));
  FractureSettings fs = settings(p);
  if (p == RemovalPolicy::Free) {
    fs.removal.max_displacement = 1.0;  // far beyond anything here: the cube stays a body
    for (int k = 0; k < 3; ++k) {
      fs.removal.region_min[k] = -1.0;
      fs.removal.region_max[k] = 1.0;
    }
  }
  CraterSettings cs;
  cs.surface_z = 4 * kH;
  sim.enable_fracture(fs, cs, "water");
  for (int s = 0; s < 50; ++s) sim.step();
  RemovalRun r;
  r.record = sim.crater()->record(sim.model(), sim.x(), sim.joint_state(), sim.time());
  r.removed_energy = sim.crater()->removed_energy();
  for (const auto& a : sim.audits()) r.max_relative = std::max(r.max_relative, a.relative);
  EXPECT_DOUBLE_EQ(sim.audits().back().removed, r.removed_energy);
  r.x = sim.x();
  return r;
}

TEST(CraterRemoval, PreCutSurfaceCubeRemovedByIsolatedAndExposedWithItsExactGeometry) {
  for (RemovalPolicy p : {RemovalPolicy::Isolated, RemovalPolicy::Exposed}) {
    SCOPED_TRACE(std::string(removal_policy_name(p)));
    const RemovalRun r = run_cut_cube(p, 3);
    const CraterMetrics& cm = r.record.metrics;
    EXPECT_EQ(r.record.removed.fragments, 1);
    EXPECT_EQ(cm.removed_tets, 6);
    // Reference-configuration geometry: round-off only (1e-12 relative).
    EXPECT_NEAR(cm.max_depth, kH, 1e-12 * kH);
    EXPECT_NEAR(cm.width, kH, 1e-12 * kH);
    EXPECT_NEAR(cm.removed_volume, kH * kH * kH, 1e-12 * kH * kH * kH);
    EXPECT_NEAR(cm.removed_mass, kRho * kH * kH * kH, 1e-12 * kRho * kH * kH * kH);
    std::printf("%s: removed %.6e m3, depth %.6e m, energy %.3e J, max audit residual %.3e\n",
                std::string(removal_policy_name(p)).c_str(), cm.removed_volume, cm.max_depth,
                r.removed_energy, r.max_relative);
    EXPECT_GE(r.removed_energy, 0.0);
    EXPECT_LT(r.max_relative, 0.02);  // the audit tolerance, removed energy included
    // The flooded void wets the faces the cube uncovered: its 4 sides and floor, 2 triangles
    // each, on the neighbours, plus the top (4x4 cells x 2) minus the cube's 2 top faces.
    EXPECT_EQ(r.record.wetted_faces, 32 - 2 + 10);
  }
}

TEST(CraterRemoval, BuriedCubeOnlyIsolatedAndFreeKeepsTheBody) {
  EXPECT_EQ(run_cut_cube(RemovalPolicy::Isolated, 1).record.metrics.removed_tets, 6);
  EXPECT_NEAR(run_cut_cube(RemovalPolicy::Isolated, 1).record.metrics.max_depth, 3 * kH, 1e-12 * kH);
  const RemovalRun exposed = run_cut_cube(RemovalPolicy::Exposed, 1);
  EXPECT_EQ(exposed.record.metrics.removed_tets, 0);
  EXPECT_EQ(exposed.record.fragments.detached, 1);  // the buried cube, dry, kept
  const RemovalRun free = run_cut_cube(RemovalPolicy::Free, 3);
  EXPECT_EQ(free.record.metrics.removed_tets, 0);
  EXPECT_EQ(free.record.fragments.detached, 1);
}

TEST(CraterRemoval, BitwiseIdenticalForOneAndTwoThreads) {
  const int saved = omp_get_max_threads();
  omp_set_num_threads(1);
  const RemovalRun a = run_cut_cube(RemovalPolicy::Isolated, 3, 0);
  omp_set_num_threads(2);
  const RemovalRun b = run_cut_cube(RemovalPolicy::Isolated, 3, 0);
  omp_set_num_threads(saved);
  ASSERT_EQ(a.x.size(), b.x.size());
  EXPECT_EQ(std::memcmp(a.x.data(), b.x.data(), a.x.size() * sizeof(double)), 0);
  EXPECT_EQ(a.removed_energy, b.removed_energy);
}

}  // namespace
}  // namespace jetgroove::fdem
